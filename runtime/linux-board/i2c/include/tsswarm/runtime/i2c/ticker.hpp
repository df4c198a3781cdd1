#pragma once
// What paces a device thread: a periodic tick. The robot uses SteadyTicker
// (absolute deadlines on CLOCK_MONOTONIC, no drift); tests use ManualTicker,
// which lets a given number of ticks through, so periods are asserted in bus
// operations per tick, never in wall-clock time.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

namespace tsswarm::runtime::i2c {

class Ticker {
 public:
  virtual ~Ticker() = default;
  // Blocks until the next tick; false once stop() was called (then forever).
  virtual bool wait_next() = 0;
  // Wakes a thread blocked in wait_next(); thread-safe, idempotent.
  virtual void stop() = 0;
};

class SteadyTicker final : public Ticker {
 public:
  explicit SteadyTicker(std::chrono::nanoseconds period);
  bool wait_next() override;
  void stop() override;
  std::uint64_t overruns() const;  // ticks that started late by a whole period or more (skipped)

 private:
  std::chrono::nanoseconds period_;
  std::chrono::steady_clock::time_point next_{};
  bool started_ = false;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool stopped_ = false;
  std::uint64_t overruns_ = 0;
};

class ManualTicker final : public Ticker {
 public:
  bool wait_next() override;
  void stop() override;
  // Lets `n` ticks through and waits until the thread has finished them and
  // is blocked in wait_next() again. False if that did not happen within
  // `limit` (the thread hangs) or the ticker was stopped.
  bool run(int n, std::chrono::milliseconds limit = std::chrono::milliseconds(10000));
  std::uint64_t ticks() const;  // ticks let through and finished

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  bool stopped_ = false;
  bool parked_ = false;
  int granted_ = 0;
  std::uint64_t done_ = 0;
  bool running_tick_ = false;
};

}  // namespace tsswarm::runtime::i2c
