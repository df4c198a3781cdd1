#pragma once
// The test's model of the coordinator's XBee and of the radio behind it: it
// decodes the coordinator's API frames (xbee_api.h), answers AT commands
// (AP, NI, SH, SL, ND with the nodes it knows), hands transmit requests to a
// callback (the TAMs' side) and answers them with a transmit status, and
// sends receive packets (the TAMs' messages) back. Faults on demand: failed
// deliveries, missing statuses, raw bytes (corrupt frames), silence.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "tsswarm/coordinator/byte_stream.hpp"
#include "tsswarm/protocol/xbee_api.h"

namespace tsswarm::coordinator::test {

inline constexpr std::uint64_t kCoordAddress = 0x0013A20040527E11ull;

class ScriptedXbee {
 public:
  struct Node {
    std::uint64_t address;
    std::string ni;
  };

  explicit ScriptedXbee(ByteStream& link) : link_(link) { xb_decoder_init(&dec_); }

  // Reads and answers everything the coordinator sent.
  void pump();
  // A packet from `src` to the coordinator (0x90).
  void receive_from(std::uint64_t src, const std::vector<std::uint8_t>& payload);
  void send_frame(const std::vector<std::uint8_t>& frame_data);
  void send_raw(const std::vector<std::uint8_t>& bytes) { link_.write(bytes); }
  void modem_status(std::uint8_t s);

  // Nodes ND reports (answered at once, one AT response each).
  std::vector<Node> nodes;
  // Returns true if delivered (status 0); unset = every transmit is delivered.
  std::function<bool(std::uint64_t dest, const std::vector<std::uint8_t>& payload)> on_transmit;
  bool answer_at = true;       // false: a dead XBee (no AT responses)
  std::uint8_t api_mode = 2;
  std::string own_ni = "COORD";
  int fail_transmits = 0;      // the next N transmits fail with NO_ACK (not handed over)
  int drop_statuses = 0;       // the next N transmits get no status at all (not handed over)

  std::vector<std::string> at_commands;  // every AT command seen, in order
  int nd_count = 0;
  struct Tx {
    std::uint8_t frame_id;
    std::uint64_t dest;
    std::vector<std::uint8_t> payload;
  };
  std::vector<Tx> transmits;  // every transmit request seen
  std::uint16_t coordinator_checksum_errors() const { return dec_.bad_checksum; }

 private:
  void handle(const std::uint8_t* fd, std::uint16_t len);
  ByteStream& link_;
  xb_decoder_t dec_{};
};

}  // namespace tsswarm::coordinator::test
