#pragma once
// PicPeer: the REAL dsPIC firmware logic (firmware/pic/logic: link_parser,
// link_writer, control_step, watchdog) running in its own thread on the far
// end of a byte channel, so that the Linux-side link client can be tested
// against it. The channel is a pseudo-terminal pair (posix_openpt; the client
// opens device_path() like /dev/ttyS0) or, for the CAN transport, one end of
// an AF_UNIX SOCK_SEQPACKET socketpair carrying `struct can_frame`
// (epuck_link_can.h fragmentation on both ends).
//
// The firmware's inputs are simulated (set_* below); its outputs (wheel
// targets, LEDs, ircom bytes it would send to a TAM) are observable. Fault
// injection: garbage bytes and bit flips on either direction, silence (a
// dead dsPIC), a restart (reboot: fresh state + unsolicited HELLO), a HELLO
// that claims another protocol version.
//
// The peer's time base is a monotonic clock, like the dsPIC's crystal
// (injectable through PicPeerConfig::clock_ms). Stable API for helper D2.
#include <array>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "pic/control_step.h"
#include "tsswarm/protocol/epuck_link_can.h"

namespace tsswarm::lb::test {

struct PicPeerConfig {
  std::uint32_t build_id = 0x12345678u;
  // Channel: a pty (default) or a CAN socketpair (can = true; the client's
  // end is then PicPeer::take_can_fd()).
  bool can = false;
  std::uint8_t can_robot_id = 0;  // ids 0x100 + id (to firmware), 0x180 + id (to host)
  // Milliseconds of the peer's clock; default: CLOCK_MONOTONIC.
  std::function<std::uint32_t()> clock_ms;
  // Sends the boot HELLO (control_announce) when the thread starts.
  bool announce_at_boot = true;
};

// The simulated sensor inputs of the firmware (ADC counts, as the hardware
// layer would fill control_sensors_t).
struct PicPeerInputs {
  std::array<std::uint16_t, EPL_PROX_COUNT> ambient{};  // IR LED off
  std::array<std::uint16_t, EPL_PROX_COUNT> lit{};      // IR LED on (ambient - reflected)
  std::array<std::uint16_t, EPL_MIC_COUNT> mic{};
  std::array<std::uint16_t, EPL_ACCEL_COUNT> accel{2048, 2048, 2048};
  bool battery_low = false;
};

// What the firmware did, as seen by its hardware layer.
struct PicPeerState {
  control_outputs_t out{};       // wheel targets (steps/s), ring LEDs, flags
  bool hello_ok = false;
  bool started = false;
  std::uint16_t period_ms = 0;
  std::uint16_t watchdog_ms = 0;
  std::uint64_t actuator_frames = 0;  // ACTUATOR frames applied (act_seq changes)
  std::uint8_t last_actuator_seq = 0;
  std::uint64_t sensor_frames = 0;    // SENSOR frames sent
  std::uint64_t bytes_in = 0;         // bytes received from the host
  std::uint64_t hellos_in = 0;        // HELLO frames from the host
  std::uint64_t restarts = 0;
  link_stats_t rx_stats{};            // the firmware parser's counters
  std::vector<std::uint8_t> ircom_sent;  // bytes the firmware sent to the TAM
};

class PicPeer {
 public:
  explicit PicPeer(PicPeerConfig cfg = {});
  ~PicPeer();
  PicPeer(const PicPeer&) = delete;
  PicPeer& operator=(const PicPeer&) = delete;

  // The pty slave path the client opens ("/dev/pts/N"); empty for CAN.
  const std::string& device_path() const { return path_; }
  // CAN: the client's end of the socketpair (ownership passes to the caller).
  int take_can_fd();

  // ---- inputs ----
  void set_inputs(const PicPeerInputs& in);
  // Convenience: ambient 3000 on every sensor, lit = 3000 - reflected[i].
  void set_reflected(const std::array<std::uint16_t, EPL_PROX_COUNT>& reflected);
  // A byte decoded by the ircom receiver (from a TAM): control_ircom_received.
  void push_ircom_received(std::uint8_t b);

  // ---- observation ----
  PicPeerState state() const;
  // Waits (bounded) until pred(state) holds; false on timeout.
  bool wait_until(const std::function<bool(const PicPeerState&)>& pred, int timeout_ms) const;

  // ---- faults ----
  // Bytes written to the host before the next frame (or at once if idle).
  void inject_to_host(std::vector<std::uint8_t> garbage);
  // XOR `mask` into byte `offset` (clamped to the frame) of the next `n`
  // frames sent to the host.
  void corrupt_next_frames_to_host(int n, std::uint8_t offset = 5, std::uint8_t mask = 0x10);
  // XOR `mask` into the next `n` bytes received from the host, after letting
  // `skip` bytes pass unharmed.
  void corrupt_next_bytes_from_host(int n, std::uint8_t mask = 0x04, int skip = 0);
  // Silent: the dsPIC neither receives nor sends (dead, unplugged cable).
  void set_silent(bool silent);
  // Reboot: control_init + the boot HELLO, as a power cycle would.
  void restart();
  // Every HELLO sent from now on claims this protocol version (0 = honest).
  void set_hello_version(std::uint8_t version);

 private:
  void run();
  void serve_once(std::uint32_t now);
  void read_input(std::uint32_t now);
  void note_frame(std::uint16_t frames_before);
  void send_tx();
  void write_frame_bytes(std::vector<std::uint8_t> bytes);
  void write_raw(const std::uint8_t* p, std::size_t n);
  std::uint32_t now_ms() const;

  PicPeerConfig cfg_;
  std::string path_;
  int fd_ = -1;         // pty master or CAN socket (peer end)
  int slave_fd_ = -1;   // held open so the pty stays configured and readable
  int client_can_fd_ = -1;
  int wake_[2] = {-1, -1};

  mutable std::mutex mu_;
  mutable std::condition_variable cv_;
  bool quit_ = false;
  control_t c_{};
  link_tx_t tx_{};
  PicPeerInputs inputs_{};
  PicPeerState st_{};
  std::vector<std::uint8_t> pending_garbage_;
  std::vector<std::uint8_t> pending_ircom_rx_;
  int corrupt_frames_ = 0;
  std::uint8_t corrupt_offset_ = 5;
  std::uint8_t corrupt_mask_ = 0x10;
  int corrupt_in_ = 0;
  int corrupt_skip_ = 0;
  std::uint8_t corrupt_in_mask_ = 0x04;
  bool silent_ = false;
  bool restart_requested_ = false;
  std::uint8_t hello_version_ = 0;
  epl_can_reasm_t reasm_{};
  std::thread th_;
};

}  // namespace tsswarm::lb::test
