// Thin C++ wrappers: all framing and layout come from xbee_api.h.
#include "tsswarm/coordinator/xbee_frames.hpp"

#include <cstdio>

#include "tsswarm/protocol/xbee_api.h"

namespace tsswarm::coordinator::xbee {
namespace {

std::uint16_t len16(std::span<const std::uint8_t> s) {
  return s.size() > XB_MAX_FRAME_DATA ? static_cast<std::uint16_t>(XB_MAX_FRAME_DATA + 1u)
                                      : static_cast<std::uint16_t>(s.size());
}

std::vector<std::uint8_t> bytes(const std::uint8_t* p, std::size_t n) { return {p, p + n}; }

}  // namespace

struct Decoder::State {
  xb_decoder_t d;
};

Decoder::Decoder() : s_(std::make_shared<State>()) { xb_decoder_init(&s_->d); }

std::optional<std::vector<std::uint8_t>> Decoder::feed(std::uint8_t byte) {
  if (xb_decoder_push(&s_->d, byte) != 1) return std::nullopt;
  return bytes(s_->d.buf, s_->d.len);
}

std::uint32_t Decoder::frames_ok() const { return s_->d.frames; }
std::uint32_t Decoder::checksum_errors() const { return s_->d.bad_checksum; }
std::uint32_t Decoder::framing_errors() const {
  return static_cast<std::uint32_t>(s_->d.oversize) + s_->d.bad_escape + s_->d.truncated;
}

std::vector<std::uint8_t> encode(std::span<const std::uint8_t> frame_data) {
  std::vector<std::uint8_t> out(XB_ENCODED_MAX(XB_MAX_FRAME_DATA));
  const std::size_t n = xb_encode(out.data(), out.size(), frame_data.data(), len16(frame_data));
  if (n == 0) throw std::length_error("XBee frame data of " + std::to_string(frame_data.size()) + " bytes (1.." +
                                      std::to_string(XB_MAX_FRAME_DATA) + ")");
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> at_command(std::uint8_t frame_id, const std::string& cmd,
                                     std::span<const std::uint8_t> param) {
  if (cmd.size() != 2) throw std::invalid_argument("AT command \"" + cmd + "\": two characters");
  std::vector<std::uint8_t> out(XB_MAX_FRAME_DATA);
  const auto n = param.size() > 255 ? 0
                                    : xb_build_at_command(out.data(), out.size(), frame_id, cmd.data(), param.data(),
                                                          static_cast<std::uint8_t>(param.size()));
  if (n == 0) throw std::length_error("AT " + cmd + ": parameter too long");
  out.resize(n);
  return out;
}

std::vector<std::uint8_t> transmit_request(std::uint8_t frame_id, std::uint64_t dest,
                                           std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out(XB_MAX_FRAME_DATA);
  const xb_addr64_t a = xb_addr64_from_u64(dest);
  const auto n = data.size() > 255 ? 0
                                   : xb_build_tx_request(out.data(), out.size(), frame_id, &a, 0, 0, data.data(),
                                                         static_cast<std::uint8_t>(data.size()));
  if (n == 0) throw std::length_error("transmit request: " + std::to_string(data.size()) + " data bytes is too many");
  out.resize(n);
  return out;
}

std::optional<AtResponse> parse_at_response(std::span<const std::uint8_t> f) {
  xb_at_response_t v{};
  if (!xb_parse_at_response(f.data(), len16(f), &v)) return std::nullopt;
  return AtResponse{v.frame_id, std::string(v.cmd, 2), v.status, bytes(v.data, v.data_len)};
}

std::optional<TransmitStatus> parse_transmit_status(std::span<const std::uint8_t> f) {
  xb_tx_status_t v{};
  if (!xb_parse_tx_status(f.data(), len16(f), &v)) return std::nullopt;
  return TransmitStatus{v.frame_id, v.retries, v.delivery, v.discovery};
}

std::optional<ReceivePacket> parse_receive_packet(std::span<const std::uint8_t> f) {
  xb_rx_packet_t v{};
  if (!xb_parse_rx_packet(f.data(), len16(f), &v)) return std::nullopt;
  return ReceivePacket{xb_addr64_to_u64(&v.src), v.options, bytes(v.data, v.data_len)};
}

std::optional<ModemStatus> parse_modem_status(std::span<const std::uint8_t> f) {
  std::uint8_t s = 0;
  if (!xb_parse_modem_status(f.data(), len16(f), &s)) return std::nullopt;
  return ModemStatus{s};
}

std::optional<NodeInfo> parse_node_info(std::span<const std::uint8_t> v) {
  xb_node_t n{};
  if (!xb_parse_node(v.data(), len16(v), &n)) return std::nullopt;
  return NodeInfo{xb_addr64_to_u64(&n.addr), std::string(n.ni, n.ni_len)};
}

std::string address_hex(std::uint64_t a) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(a));
  return buf;
}

}  // namespace tsswarm::coordinator::xbee
