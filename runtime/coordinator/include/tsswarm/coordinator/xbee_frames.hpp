#pragma once
// C++ views of the XBee API frames the coordinator uses. Every byte of
// framing, escaping, checksums and field layout is done by the shared C99
// header protocol/include/tsswarm/protocol/xbee_api.h (the same code as the
// TAM firmware); this file only moves its results into C++ types.
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace tsswarm::coordinator::xbee {

inline constexpr std::uint64_t kBroadcast = 0x000000000000FFFFull;

// Frame-data types (byte 0 of the frame data).
inline constexpr std::uint8_t kAtCommand = 0x08, kAtResponse = 0x88, kTransmitRequest = 0x10,
                              kTransmitStatus = 0x8B, kReceivePacket = 0x90, kModemStatus = 0x8A;

// A whole escaped API-mode-2 frame (0x7E, length, data, checksum) of `frame_data`.
std::vector<std::uint8_t> encode(std::span<const std::uint8_t> frame_data);

// Byte-at-a-time decoder with resynchronisation on the next 0x7E.
class Decoder {
 public:
  Decoder();
  // Feeds one received byte; returns the frame data of a frame it completes.
  std::optional<std::vector<std::uint8_t>> feed(std::uint8_t byte);
  std::uint32_t frames_ok() const;
  std::uint32_t checksum_errors() const;
  std::uint32_t framing_errors() const;  // bad length, truncated frame, bad escape, ...

 private:
  struct State;
  std::shared_ptr<State> s_;
};

std::vector<std::uint8_t> at_command(std::uint8_t frame_id, const std::string& cmd,
                                     std::span<const std::uint8_t> param = {});
std::vector<std::uint8_t> transmit_request(std::uint8_t frame_id, std::uint64_t dest,
                                           std::span<const std::uint8_t> data);

struct AtResponse {
  std::uint8_t frame_id = 0;
  std::string command;  // two characters
  std::uint8_t status = 0;  // 0 OK, 1 ERROR, 2 invalid command, 3 invalid parameter
  std::vector<std::uint8_t> value;
};
struct TransmitStatus {
  std::uint8_t frame_id = 0;
  std::uint8_t retries = 0;
  std::uint8_t delivery = 0;  // 0 = success
  std::uint8_t discovery = 0;
};
struct ReceivePacket {
  std::uint64_t source = 0;
  std::uint8_t options = 0;
  std::vector<std::uint8_t> data;
};
struct ModemStatus {
  std::uint8_t status = 0;
};
// One node of an ND answer (the AT response's value).
struct NodeInfo {
  std::uint64_t address = 0;
  std::string ni;
};

std::optional<AtResponse> parse_at_response(std::span<const std::uint8_t> frame_data);
std::optional<TransmitStatus> parse_transmit_status(std::span<const std::uint8_t> frame_data);
std::optional<ReceivePacket> parse_receive_packet(std::span<const std::uint8_t> frame_data);
std::optional<ModemStatus> parse_modem_status(std::span<const std::uint8_t> frame_data);
std::optional<NodeInfo> parse_node_info(std::span<const std::uint8_t> nd_value);

// "0013a20040a1b2c3" (16 lower-case hex digits).
std::string address_hex(std::uint64_t a);

}  // namespace tsswarm::coordinator::xbee
