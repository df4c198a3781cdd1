#pragma once
// Range-and-bearing board driver (I2C 0x20, register map in
// protocol/include/tsswarm/protocol/rab_i2c.h, docs/protocols/rab-board.md).
//
// Threads: an emitter thread re-sends the current message every 20 ms (one
// bus operation per tick in steady state, for all-same and per-emitter data
// alike: the board keeps aux and the stored data between writes); a receiver
// thread polls the board (status block, then one 12-byte block per message)
// and buffers the packets. The controller thread only touches RabActuator /
// RabSensor and the two step calls, which take a short mutex and never wait
// for the bus:
//   sense()  (the loop's sense phase): the packets received since the last
//            sense() become packets();
//   act()    (the loop's act phase): this step's send_all/send_on/silence
//            calls take effect (the emitter thread sends them from its next tick).
// Payload <-> 32-bit data word: data = p[0] | p[1] << 8 | p[2] << 16 | p[3] << 24
// (the frame goes LSB first, so p[0] is first on the air).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "tsswarm/hal/rab.hpp"
#include "tsswarm/runtime/i2c/i2c_bus.hpp"
#include "tsswarm/runtime/i2c/ticker.hpp"

namespace tsswarm::runtime::i2c {

// Range model of platform.md: range_cm = k * exp(a + b * raw).
inline constexpr double kRabRangeA = 9.06422181283387;
inline constexpr double kRabRangeB = -0.00565074879677167;
inline constexpr double kRabDefaultK = 0.0867438559;
double rab_range_cm(double k, double raw);

struct RabDriverConfig {
  std::uint8_t address = 0x20;          // 7-bit
  std::uint8_t tx_power = 100;          // register 12: 0 = longest range .. 255
  double range_k = kRabDefaultK;        // from the calibration file (read_rab_calibration)
  std::chrono::milliseconds emit_period{20};
  std::chrono::milliseconds poll_period{10};
  std::size_t max_buffered_packets = 256;  // per step; more are dropped and counted
};

struct RabDriverStats {
  std::uint64_t emit_ticks = 0;
  std::uint64_t poll_ticks = 0;
  std::uint64_t sends = 0;             // frames requested from the board
  std::uint64_t packets = 0;           // packets delivered to sense()
  std::uint64_t bus_errors = 0;        // failed transfers (both threads)
  std::uint64_t rejected_blocks = 0;   // message blocks with impossible values (discarded)
  std::uint64_t dropped_packets = 0;   // buffer full (controller not stepping)
  std::uint64_t bad_emitter_index = 0; // send_on() with an index outside 0..11
  std::uint64_t board_resets = 0;      // board found with boot configuration again (re-initialised)
  std::uint16_t board_lost = 0;        // board's "messages lost" counter (0x31), last read
};

class RabDriver final : public hal::RabActuator, public hal::RabSensor {
 public:
  // Periods from `cfg` (SteadyTicker). The bus must outlive the driver.
  RabDriver(I2cBus& bus, const RabDriverConfig& cfg);
  // Injected tickers (tests): the emitter thread ticks on `emit`, the receiver on `poll`.
  RabDriver(I2cBus& bus, const RabDriverConfig& cfg, std::unique_ptr<Ticker> emit, std::unique_ptr<Ticker> poll);
  ~RabDriver() override;  // stop()
  RabDriver(const RabDriver&) = delete;
  RabDriver& operator=(const RabDriver&) = delete;

  // Initialises the board (data length 32, calculation on board, TX power,
  // counters cleared) and starts both threads. Returns the initialisation's
  // result; on failure the threads still start (degraded, retried every tick).
  I2cResult start();
  // Stops emitting (no further frames are requested; the board finishes the
  // one frame it may have on the air, <= 7.8 ms) and joins both threads.
  void stop();

  // hal::RabActuator (the controller thread)
  void send_all(const hal::RabPayload& p) override;
  void send_on(int emitter, const hal::RabPayload& p) override;
  void silence() override;
  // hal::RabSensor (the controller thread)
  std::span<const hal::RabPacket> packets() const override { return step_packets_; }
  // The board's raw range (0..4096) of each packet, parallel to packets()
  // (the calibration tool averages these).
  std::span<const std::uint16_t> raw_ranges() const { return step_raw_; }

  void sense();
  void act();

  bool degraded() const;          // the last bus operation failed (either thread)
  std::string last_error() const; // the last failure's text ("" if none yet)
  RabDriverStats stats() const;

  static std::uint32_t word_from_payload(const hal::RabPayload& p);
  static hal::RabPayload payload_from_word(std::uint32_t w);

  // What the emitters carry (published by act()): mask = emitters sending.
  struct EmitState {
    std::array<std::uint32_t, hal::kRabEmitterCount> data{};
    std::uint16_t mask = 0;
  };

 private:
  void emit_loop();
  void poll_loop();
  bool emit_tick();   // false on a bus error
  bool poll_tick();
  I2cResult init_board();
  I2cResult load_aux(std::uint32_t aux24);
  void note_error(const I2cResult& r, const char* what);
  void note_ok(int which);

  I2cBus& bus_;
  RabDriverConfig cfg_;
  std::unique_ptr<Ticker> emit_ticker_, poll_ticker_;
  std::thread emit_thread_, poll_thread_;
  bool running_ = false;

  // controller side (controller thread only)
  EmitState staged_;
  bool combine_ = false;
  std::vector<hal::RabPacket> step_packets_;
  std::vector<std::uint16_t> step_raw_;

  // serialises the threads' multi-transaction sequences on the board
  std::mutex board_mu_;
  std::uint64_t staged_bad_index_ = 0;  // controller thread, published by act()

  // shared (mu_)
  mutable std::mutex mu_;
  EmitState published_;
  std::vector<hal::RabPacket> inbox_;
  std::vector<std::uint16_t> inbox_raw_;
  RabDriverStats stats_;
  std::string last_error_;
  bool emit_failed_ = false, poll_failed_ = false;
  std::atomic<bool> need_init_{true};
  std::atomic<std::uint32_t> board_gen_{0};  // +1 at every (re)initialisation

  // emitter thread only: what the board holds
  bool aux_known_ = false;
  std::uint32_t aux_ = 0;  // low 24 bits
  std::uint16_t stored_mask_ = 0;
  std::array<std::uint32_t, hal::kRabEmitterCount> stored_{};
  bool stored_known_ = false;
  std::uint32_t seen_gen_ = 0;
};

}  // namespace tsswarm::runtime::i2c
