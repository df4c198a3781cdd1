#pragma once
// The coordinator's side of its XBee in API mode 2: AT commands with frame
// IDs, answer matching, timeouts and retries; node discovery (ND); transmit
// requests tracked to their transmit status, retried; modem status and
// received packets handed to callbacks. Time is injected: poll(now_s) reads
// what the stream has, dispatches it and expires what is overdue.
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tsswarm/coordinator/byte_stream.hpp"
#include "tsswarm/coordinator/xbee_frames.hpp"

namespace tsswarm::coordinator {

struct XbeeOptions {
  double at_timeout_s = 1.0;        // wait for an AT response
  int at_retries = 2;               // resends after the first try
  double transmit_timeout_s = 5.0;  // wait for a transmit status (DigiMesh may take seconds)
  int transmit_retries = 2;         // resends after a failed delivery or a missing status
  double nd_window_s = 15.0;        // ND answers are collected this long (DigiMesh NT default 13 s)
};

struct XbeeCounters {
  std::uint64_t frames_in = 0;
  std::uint64_t checksum_errors = 0;
  std::uint64_t framing_errors = 0;
  std::uint64_t unparsable_frames = 0;  // right checksum, wrong layout or unknown type
  std::uint64_t unmatched_responses = 0;  // AT responses / transmit statuses with no request waiting
  std::uint64_t at_responses = 0;  // AT responses matched to a request (ND answers included)
  std::uint64_t at_timeouts = 0;
  std::uint64_t transmit_retries = 0;
  std::uint64_t transmit_failures = 0;
  std::uint64_t frames_out = 0;
};

class XbeeClient {
 public:
  using AtDone = std::function<void(const std::optional<xbee::AtResponse>&)>;  // nullopt = no answer
  using TxDone = std::function<void(bool delivered, std::uint8_t last_delivery_status)>;

  XbeeClient(ByteStream& link, XbeeOptions o = {});

  // Sends AT command `cmd`; `done` gets the response (or nullopt after the
  // retries all timed out).
  void at(const std::string& cmd, std::vector<std::uint8_t> param, AtDone done);
  // Node discovery: every node that answers within nd_window_s goes to
  // on_node; `done` (optional) is called when the window closes.
  void discover(std::function<void()> done = {});
  bool discovering() const { return nd_id_ != 0; }
  // Sends `data` to `dest`; `done` learns whether it was delivered.
  void transmit(std::uint64_t dest, std::vector<std::uint8_t> data, TxDone done = {});

  void poll(double now_s);
  double now_s() const { return now_; }

  std::function<void(const xbee::ReceivePacket&)> on_receive;
  std::function<void(const xbee::NodeInfo&)> on_node;
  std::function<void(std::uint8_t)> on_modem_status;

  const XbeeCounters& counters() const;
  std::size_t pending() const { return at_.size() + tx_.size(); }

 private:
  struct PendingAt {
    std::string cmd;
    std::vector<std::uint8_t> param;
    AtDone done;
    double deadline_s;
    int tries_left;
  };
  struct PendingTx {
    std::uint64_t dest;
    std::vector<std::uint8_t> data;
    TxDone done;
    double deadline_s;
    int tries_left;
  };
  std::uint8_t next_id();
  void send(const std::vector<std::uint8_t>& frame_data);
  void handle(const std::vector<std::uint8_t>& frame_data);
  void send_tx(std::uint8_t id, const PendingTx& p);

  ByteStream& link_;
  XbeeOptions o_;
  xbee::Decoder decoder_;
  mutable XbeeCounters counters_;
  double now_ = 0;
  std::uint8_t last_id_ = 0;
  std::map<std::uint8_t, PendingAt> at_;
  std::map<std::uint8_t, PendingTx> tx_;
  std::uint8_t nd_id_ = 0;
  double nd_end_s_ = 0;
  std::function<void()> nd_done_;
};

}  // namespace tsswarm::coordinator
