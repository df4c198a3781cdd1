#pragma once
// EpuckLinkClient: the Linux side of the e-puck dsPIC link
// (docs/protocols/epuck-link.md, docs/runtime/link.md). Every byte goes
// through the protocol header's codec (epuck_link.h) and the firmware's own
// byte receiver (firmware/pic/logic/link_parser.c) and frame writer, so
// there is no second codec.
//
// Use, from the robot loop's single thread:
//   EpuckLinkClient link(transport, cfg);
//   link.connect();                 // HELLO (version, build ids), START; throws LinkError
//   every step:  link.sense(wait);  // one SENSOR frame in, counters, silence check
//                ... controller (through the hal adapters, link_hal.hpp) ...
//                link.act();        // one ACTUATOR frame out (nothing while degraded)
//   link.stop();                    // STOP: wheels stop, LEDs off (shutdown)
//
// Faults: a frame failing any check is never applied (the parser drops it
// and the counters say why). No SENSOR for `silent_steps` steps, a dsPIC that
// restarts (unsolicited HELLO), refuses ACTUATOR, or a transport error:
// degraded() turns true with last_error() saying why, the actuator command is
// cleared (wheels 0, LEDs off, ircom queue emptied) and nothing is sent but
// HELLO every `hello_retry_steps` steps; the handshake is redone and the link
// recovers on its own when the dsPIC answers. A version or build-id mismatch
// is permanent (connect() throws; degraded stays true).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pic/link_parser.h"
#include "pic/link_writer.h"
#include "tsswarm/lb/link/byte_transport.hpp"
#include "tsswarm/lb/link/link_error.hpp"
#include "tsswarm/protocol/epuck_link.h"

namespace tsswarm::lb {

struct LinkClientConfig {
  std::uint32_t host_build_id = 0;                          // sent in HELLO
  std::optional<std::uint32_t> expected_firmware_build_id;  // unset: any build accepted
  std::uint16_t watchdog_ms = EPL_WATCHDOG_DEFAULT_MS;      // requested in HELLO
  std::uint16_t period_ms = EPL_PERIOD_DEFAULT_MS;          // SENSOR period requested in START
  int reply_timeout_ms = 200;  // wait per attempt for HELLO / ACK (doc: HELLO every 200 ms)
  int attempts = 5;            // connect() and commands: tries before LinkError
  int silent_steps = 3;        // steps without a SENSOR frame -> degraded (doc: 3 periods)
  int hello_retry_steps = 2;   // while degraded: HELLO every this many steps
  int idle_flush_ms = 20;      // a partial frame this long idle is given up (CONTROL_IDLE_FLUSH_MS)
  // ircom listening (IR receivers decode TAM words instead of measuring
  // proximity): a repeating pattern of `listen_steps` listening steps then
  // `proximity_steps` measuring steps. listen_steps = 0: never listen;
  // proximity_steps = 0: always listen.
  int listen_steps = 2;
  int proximity_steps = 1;
};

// This side's counters (monotonic, 64-bit) since construction.
struct LinkCounters {
  // the receiver of the dsPIC's frames (link_parser), accumulated
  std::uint64_t bad_crc = 0;
  std::uint64_t bad_length = 0;
  std::uint64_t unknown_type = 0;
  std::uint64_t seq_gaps = 0;       // the dsPIC's SEQ discontinuities
  std::uint64_t discarded = 0;      // bytes skipped while hunting for SOF
  std::uint64_t frames_received = 0;
  std::uint64_t sensor_frames = 0;
  std::uint64_t actuator_frames_sent = 0;
  std::uint64_t missed_steps = 0;   // steps (while running) without a SENSOR frame
  std::uint64_t actuator_not_applied = 0;  // SENSOR's actuator SEQ != the last one sent
  std::uint64_t naks = 0;
  std::uint64_t handshakes = 0;     // completed HELLO + START
  std::uint64_t degraded_entries = 0;
  std::uint64_t firmware_restarts = 0;  // unsolicited HELLO while running
  std::uint64_t transport_errors = 0;
  std::uint64_t watchdog_frames = 0;    // SENSOR frames with the watchdog flag set
};

// The desired actuator state, kept until changed (the whole state is sent
// in every ACTUATOR frame). Units of the link: steps/s, LED bit masks.
struct LinkCommand {
  std::int16_t left_sps = 0;
  std::int16_t right_sps = 0;
  std::uint8_t ring_leds = 0;
  bool front_led = false;
  bool body_led = false;
};

class EpuckLinkClient {
 public:
  enum class State { idle, awaiting_hello, awaiting_start, running, stopped, failed };

  // `transport` must outlive the client. Nothing is sent until connect().
  EpuckLinkClient(ByteTransport& transport, LinkClientConfig cfg = {});

  // ---- commands (blocking, bounded: attempts x reply_timeout_ms) ----
  // Handshake and START. LinkError naming the device on no answer, version or
  // build-id mismatch, or a refused START.
  void connect();
  void start();                               // START again after stop()
  void stop();                                // STOP, ACK awaited
  void reset(std::uint8_t kind = EPL_RESET_STATE);  // RESET, ACK awaited; then connect() again
  // Best effort at shutdown: STOP once, no throw. True if it was acknowledged.
  bool shutdown() noexcept;

  // ---- per step ----
  // Reads what the dsPIC sent, waiting at most wait_ms for a SENSOR frame that
  // is new in this step. True when one arrived. Never throws: faults become
  // degraded() + last_error().
  bool sense(int wait_ms);
  // Sends this step's ACTUATOR frame (or, while degraded, HELLO retries).
  // Never throws.
  void act();

  // ---- the command the hal adapters write ----
  LinkCommand& command() { return cmd_; }
  const LinkCommand& command() const { return cmd_; }
  // Queues ircom bytes for the TAM; up to EPL_IRCOM_MAX go in each ACTUATOR.
  void queue_ircom(std::uint8_t b);
  // Incremented every time the command is cleared on entering degraded, so
  // adapters can tell their cached values are void.
  std::uint64_t command_epoch() const { return epoch_; }

  // ---- the latest readings ----
  bool fresh() const { return fresh_; }                     // a SENSOR arrived in this step
  bool have_sensor() const { return have_sensor_; }         // one arrived since (re)connection
  const epl_sensor_t& sensor() const { return sensor_; }    // the newest (zeros while degraded)
  // Proximity of the newest SENSOR frame that measured it (PROX_VALID), held
  // across listening steps; all 0 before the first one and while degraded.
  const std::array<std::uint16_t, EPL_PROX_COUNT>& reflected() const { return prox_; }
  bool prox_known() const { return prox_known_; }
  // ircom bytes received in this step's SENSOR frame(s), oldest first.
  std::span<const std::uint8_t> ircom_received() const { return ircom_in_; }

  // ---- health ----
  bool degraded() const { return degraded_; }
  const std::string& last_error() const { return last_error_; }
  State state() const { return state_; }
  const LinkCounters& counters() const { return n_; }
  // The dsPIC's own counters (EPL_ERR_*) as its last SENSOR frame reported
  // them, and their increase (mod 65536 differences summed) since this
  // client first heard from it.
  const std::array<std::uint16_t, EPL_ERR_COUNT>& firmware_errors_raw() const { return fw_raw_; }
  const std::array<std::uint64_t, EPL_ERR_COUNT>& firmware_errors() const { return fw_total_; }
  // From the dsPIC's HELLO.
  std::uint32_t firmware_build_id() const { return fw_hello_.build_id; }
  std::uint16_t firmware_watchdog_ms() const { return fw_hello_.watchdog_ms; }
  const std::string& device() const { return transport_.name(); }
  std::uint64_t step_count() const { return step_; }

 private:
  template <class Done>
  void pump(int timeout_ms, Done done);
  std::size_t read_available(int timeout_ms);
  void handle(const link_frame_t& f);
  void on_hello(const link_frame_t& f);
  void on_sensor(const link_frame_t& f);
  std::uint8_t send(std::uint8_t type, const std::uint8_t* payload, std::uint8_t len);
  void send_hello();
  void send_start();
  void await_ack(std::uint8_t type, std::uint8_t seq, const char* what);
  void begin_handshake();
  void enter_degraded(const std::string& why);
  void fail(const std::string& why);
  void collect_parser_stats();

  ByteTransport& transport_;
  LinkClientConfig cfg_;
  link_parser_t rx_{};
  link_writer_t writer_{};
  link_stats_t seen_{};
  State state_ = State::idle;
  bool degraded_ = true;
  std::string last_error_;
  LinkCommand cmd_{};
  std::vector<std::uint8_t> ircom_out_;
  std::uint64_t epoch_ = 0;
  std::uint64_t step_ = 0;
  std::uint64_t hello_step_ = 0;
  int missed_ = 0;
  bool fresh_ = false;
  bool have_sensor_ = false;
  epl_sensor_t sensor_{};
  std::array<std::uint16_t, EPL_PROX_COUNT> prox_{};
  bool prox_known_ = false;
  std::vector<std::uint8_t> ircom_in_;
  std::array<std::uint16_t, EPL_ERR_COUNT> fw_raw_{};
  std::array<std::uint64_t, EPL_ERR_COUNT> fw_total_{};
  bool fw_known_ = false;
  epl_hello_t fw_hello_{};
  std::uint8_t start_seq_ = 0;
  std::uint8_t last_act_seq_ = 0;
  bool act_sent_ = false;
  // the answer awaited by a blocking command
  bool want_ack_ = false;
  std::uint8_t want_type_ = 0;
  std::uint8_t want_seq_ = 0;
  bool got_ack_ = false;
  std::uint8_t ack_code_ = 0;
  LinkCounters n_{};
};

}  // namespace tsswarm::lb
