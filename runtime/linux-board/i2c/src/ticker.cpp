// Tickers (ticker.hpp).
#include "tsswarm/runtime/i2c/ticker.hpp"

namespace tsswarm::runtime::i2c {

SteadyTicker::SteadyTicker(std::chrono::nanoseconds period) : period_(period) {}

bool SteadyTicker::wait_next() {
  std::unique_lock lock(mu_);
  if (stopped_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    next_ = now;
    return true;  // the first tick is immediate
  }
  next_ += period_;
  if (now - next_ >= period_) {  // a whole period late: skip the missed ticks, no burst
    overruns_ += static_cast<std::uint64_t>((now - next_) / period_);
    next_ = now;
  }
  cv_.wait_until(lock, next_, [this] { return stopped_; });
  return !stopped_;
}

void SteadyTicker::stop() {
  std::lock_guard lock(mu_);
  stopped_ = true;
  cv_.notify_all();
}

std::uint64_t SteadyTicker::overruns() const {
  std::lock_guard lock(mu_);
  return overruns_;
}

bool ManualTicker::wait_next() {
  std::unique_lock lock(mu_);
  if (running_tick_) {
    running_tick_ = false;
    ++done_;
  }
  parked_ = true;
  cv_.notify_all();
  cv_.wait(lock, [this] { return stopped_ || granted_ > 0; });
  parked_ = false;
  if (stopped_) return false;
  --granted_;
  running_tick_ = true;
  return true;
}

void ManualTicker::stop() {
  std::lock_guard lock(mu_);
  stopped_ = true;
  cv_.notify_all();
}

bool ManualTicker::run(int n, std::chrono::milliseconds limit) {
  std::unique_lock lock(mu_);
  const auto deadline = std::chrono::steady_clock::now() + limit;  // a hang guard only, never asserted on
  if (!cv_.wait_until(lock, deadline, [this] { return stopped_ || (parked_ && granted_ == 0); })) return false;
  if (stopped_) return false;
  const std::uint64_t target = done_ + static_cast<std::uint64_t>(n);
  granted_ += n;
  cv_.notify_all();
  return cv_.wait_until(lock, deadline, [&] { return stopped_ || (done_ >= target && parked_ && granted_ == 0); }) &&
         !stopped_;
}

std::uint64_t ManualTicker::ticks() const {
  std::lock_guard lock(mu_);
  return done_;
}

}  // namespace tsswarm::runtime::i2c
