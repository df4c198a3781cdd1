// The step loop and the project's one wall-clock reader (MonotonicClock).
#include "tsswarm/runtime/robot/step_loop.hpp"

#include <cerrno>
#include <ctime>
#include <stdexcept>
#include <utility>

namespace tsswarm::runtime::robot {

std::int64_t MonotonicClock::now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void MonotonicClock::sleep_until_ns(std::int64_t t_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(t_ns % 1000000000LL);
  // Returns EINTR when a signal handler ran: the loop then checks its stop
  // flag and sleeps again if it is not set.
  (void)clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

StepLoop::StepLoop(LoopClock& clock, std::int64_t period_ns, std::function<void(const Overrun&)> on_overrun)
    : clock_(clock), period_ns_(period_ns), on_overrun_(std::move(on_overrun)) {
  if (period_ns <= 0) throw std::invalid_argument("StepLoop: period must be > 0 ns");
}

LoopStats StepLoop::run(const std::function<void(std::uint64_t)>& step, const std::function<bool()>& stop,
                        std::uint64_t max_steps) {
  const std::int64_t t0 = clock_.now_ns();
  std::uint64_t tick = 0;  // index of the deadline the next step starts at
  for (std::uint64_t k = 0; max_steps == 0 || k < max_steps; ++k) {
    const std::int64_t deadline = t0 + static_cast<std::int64_t>(tick) * period_ns_;
    // Wait for the deadline; a signal wakes the sleep early.
    for (;;) {
      if (stop()) return stats_;
      if (clock_.now_ns() >= deadline) break;
      clock_.sleep_until_ns(deadline);
    }
    const std::int64_t start = clock_.now_ns();
    step(k);
    const std::int64_t end = clock_.now_ns();
    ++stats_.steps;
    const std::int64_t took = end - start;
    if (took > stats_.worst_step_ns) stats_.worst_step_ns = took;

    ++tick;
    const std::int64_t next = t0 + static_cast<std::int64_t>(tick) * period_ns_;
    if (end > next) {
      // Overrun: skip every deadline already past, keep the grid.
      const std::int64_t late = end - next;
      // The deadlines next, next + P, ... that are <= end are gone: the next
      // step starts at the first deadline after `end`.
      const auto skipped = static_cast<std::uint64_t>(late / period_ns_) + 1;
      tick += skipped;
      ++stats_.overruns;
      stats_.skipped_deadlines += skipped;
      stats_.last_overrun_ns = late;
      if (late > stats_.worst_overrun_ns) stats_.worst_overrun_ns = late;
      if (on_overrun_) on_overrun_(Overrun{k, took, late, skipped});
    }
  }
  return stats_;
}

}  // namespace tsswarm::runtime::robot
