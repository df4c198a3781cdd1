#pragma once
// The 100 ms sense -> control -> act pacing (docs/runtime/robot.md, "The
// loop"). Step k starts at the absolute deadline t0 + k * period, so the
// period never drifts whatever a step costs. A step that ends after the next
// deadline is an overrun: it is counted and logged with its duration, and the
// deadlines it missed are skipped (the next step starts at the next deadline
// still ahead; no burst of catch-up steps). The clock is injected: the real
// one (MonotonicClock) is the only wall-clock reader of the project; tests use
// a fake.
#include <cstdint>
#include <functional>

namespace tsswarm::runtime::robot {

class LoopClock {
 public:
  virtual ~LoopClock() = default;
  // Monotonic time, ns, from an arbitrary origin.
  virtual std::int64_t now_ns() = 0;
  // Sleeps until now_ns() >= t_ns, or returns early when a signal arrives.
  virtual void sleep_until_ns(std::int64_t t_ns) = 0;
};

// CLOCK_MONOTONIC with clock_nanosleep(TIMER_ABSTIME).
class MonotonicClock final : public LoopClock {
 public:
  std::int64_t now_ns() override;
  void sleep_until_ns(std::int64_t t_ns) override;
};

struct LoopStats {
  std::uint64_t steps = 0;            // steps run
  std::uint64_t overruns = 0;         // steps that ended after the next deadline
  std::uint64_t skipped_deadlines = 0;  // deadlines missed because of overruns
  std::int64_t last_overrun_ns = 0;   // by how much the last overrun missed its deadline
  std::int64_t worst_overrun_ns = 0;
  std::int64_t worst_step_ns = 0;     // longest step (sense + control + act)
};

struct Overrun {
  std::uint64_t step;         // the step that ran late
  std::int64_t step_ns;       // how long it took
  std::int64_t late_ns;       // how far past the next deadline it ended
  std::uint64_t skipped;      // deadlines skipped
};

class StepLoop {
 public:
  // `period_ns` > 0. `on_overrun` (may be empty) is called after each overrun.
  StepLoop(LoopClock& clock, std::int64_t period_ns, std::function<void(const Overrun&)> on_overrun = {});

  // Runs `step(k)` for k = 0, 1, ... at its deadline until `stop()` is true
  // (checked before each sleep and after each wake-up) or `max_steps` steps
  // ran (0 = no limit). The first step starts at once.
  LoopStats run(const std::function<void(std::uint64_t)>& step, const std::function<bool()>& stop,
                std::uint64_t max_steps = 0);

  const LoopStats& stats() const { return stats_; }

 private:
  LoopClock& clock_;
  std::int64_t period_ns_;
  std::function<void(const Overrun&)> on_overrun_;
  LoopStats stats_;
};

}  // namespace tsswarm::runtime::robot
