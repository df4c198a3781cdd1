#pragma once
// The emulated I2C devices of one robot behind a socket: a FakeI2cBus with
// the range-and-bearing board (real firmware logic), the ground sensor and
// the RGB LEDs, served by I2cSocketServer. What tsswarm-i2c-model-server
// runs; tests (and helper D2's end-to-end test, in-process if it likes) can
// embed it. The robot reaches it with the bus spec "unix:<socket_path>".
#include <array>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "tsswarm/hal/rab.hpp"
#include "tsswarm/runtime/i2c/device_models.hpp"
#include "tsswarm/runtime/i2c/socket_i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

// A simulated neighbour whose messages the board receives.
struct BenchNeighbour {
  hal::RabPayload payload{1, 0, 0, 0};
  double bearing_rad = 0.0;   // CCW, 0 = front
  double range_cm = 20.0;     // converted to raw with k (the default k unless set)
  double k = 0.0867438559;
  int every_ms = 100;         // one message per this many ms of air time
};

struct ModelBenchConfig {
  std::string socket_path;
  std::optional<BenchNeighbour> neighbour;
  std::array<std::uint16_t, 3> ground_raw{800, 800, 800};
  // Advance the board's 100 us slots in (approximately) real time on a
  // thread: 200 slots every 20 ms. Off: the board only changes through I2C
  // and advance_ms() (deterministic tests).
  bool real_time_air = true;
};

class ModelBench {
 public:
  explicit ModelBench(ModelBenchConfig cfg);
  ~ModelBench();  // stop()
  ModelBench(const ModelBench&) = delete;
  ModelBench& operator=(const ModelBench&) = delete;

  void start();  // throws std::runtime_error naming the socket path
  void stop();
  // Runs `ms` of air time now (slots, neighbour messages).
  void advance_ms(int ms);

  FakeI2cBus& bus() { return bus_; }
  RabBoardModel& rab() { return rab_; }
  GroundSensorModel& ground() { return ground_; }
  RgbLedModel& leds() { return leds_; }
  const std::string& socket_path() const { return cfg_.socket_path; }
  // Frames the robot's emitters sent (decoded by the firmware's receiver).
  std::uint64_t frames_emitted() const { return frames_emitted_.load(); }
  std::uint32_t last_emitted_data() const { return last_data_.load(); }

 private:
  void air_loop();
  ModelBenchConfig cfg_;
  FakeI2cBus bus_;
  RabBoardModel rab_;
  GroundSensorModel ground_;
  RgbLedModel leds_;
  I2cSocketServer server_;
  std::thread air_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool running_ = false;
  int neighbour_ms_ = 0;
  std::atomic<std::uint64_t> frames_emitted_{0};
  std::atomic<std::uint32_t> last_data_{0};
};

// Raw range (0..4096) that the range model maps to `range_cm` with factor k.
std::uint16_t rab_raw_for_range_cm(double range_cm, double k);

}  // namespace tsswarm::runtime::i2c
