// Emulated I2C devices behind a socket (model_bench.hpp).
#include "tsswarm/runtime/i2c/model_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "tsswarm/runtime/i2c/rab_driver.hpp"

namespace tsswarm::runtime::i2c {

std::uint16_t rab_raw_for_range_cm(double range_cm, double k) {
  const double raw = (std::log(range_cm / k) - kRabRangeA) / kRabRangeB;
  return static_cast<std::uint16_t>(std::clamp(std::lround(raw), 0L, 4096L));
}

ModelBench::ModelBench(ModelBenchConfig cfg) : cfg_(std::move(cfg)), server_(bus_, cfg_.socket_path) {
  bus_.set_log_limit(0);  // a long-running server: no transfer log
  bus_.attach(RAB_I2C_ADDRESS, rab_);
  bus_.attach(kGroundSensorAddress, ground_);
  bus_.attach(kRgbLedAddress, leds_);
  ground_.set_raw(cfg_.ground_raw);
}

ModelBench::~ModelBench() { stop(); }

void ModelBench::start() {
  if (running_) return;
  server_.start();
  running_ = true;
  stop_ = false;
  if (cfg_.real_time_air) air_ = std::thread([this] { air_loop(); });
}

void ModelBench::stop() {
  if (!running_) return;
  {
    std::lock_guard lock(mu_);
    stop_ = true;
    cv_.notify_all();
  }
  if (air_.joinable()) air_.join();
  server_.stop();
  running_ = false;
}

void ModelBench::advance_ms(int ms) {
  for (int t = 0; t < ms; ++t) {
    rab_.run_slots(10);  // 10 x 100 us
    if (cfg_.neighbour) {
      const BenchNeighbour& n = *cfg_.neighbour;
      if (++neighbour_ms_ >= std::max(1, n.every_ms)) {
        neighbour_ms_ = 0;
        const auto b = static_cast<std::int16_t>(std::lround(std::remainder(n.bearing_rad, 2.0 * std::numbers::pi) * 1e4));
        rab_.deliver(RabDriver::word_from_payload(n.payload), b, rab_raw_for_range_cm(n.range_cm, n.k));
      }
    }
  }
  for (const auto& e : rab_.take_emitted()) {
    ++frames_emitted_;
    last_data_ = e.data;
  }
  (void)rab_.take_slot_masks();
}

void ModelBench::air_loop() {
  std::unique_lock lock(mu_);
  while (!stop_) {
    lock.unlock();
    advance_ms(20);
    lock.lock();
    cv_.wait_for(lock, std::chrono::milliseconds(20), [this] { return stop_; });
  }
}

}  // namespace tsswarm::runtime::i2c
