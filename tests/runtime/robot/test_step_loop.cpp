// The step loop's scheduling against an injected clock: absolute deadlines
// (no drift), overruns counted with their duration, missed deadlines
// skipped, early wake-ups (signals) handled, the stop flag honoured.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "tsswarm/runtime/robot/step_loop.hpp"

namespace rr = tsswarm::runtime::robot;

namespace {

constexpr std::int64_t kP = 100'000'000;  // 100 ms

// Time moves only when the loop sleeps (to the deadline, plus `oversleep_ns`,
// as a real kernel wakes late) or a step "works" (the test advances it).
struct FakeClock final : rr::LoopClock {
  std::int64_t t = 5'000'000'000;  // arbitrary origin
  std::int64_t oversleep_ns = 0;
  int early_wakeups = 0;  // the next N sleeps return half-way (a signal)
  std::vector<std::int64_t> sleeps;
  std::int64_t now_ns() override { return t; }
  void sleep_until_ns(std::int64_t target) override {
    sleeps.push_back(target);
    if (early_wakeups > 0) {
      --early_wakeups;
      t += (target - t) / 2;
      return;
    }
    if (target > t) t = target + oversleep_ns;
  }
};

}  // namespace

TEST(RobotStepLoop, StepsStartOnAbsoluteDeadlinesWithoutDrift) {
  FakeClock clock;
  clock.oversleep_ns = 80'000;  // each wake-up 80 us late
  const std::int64_t t0 = clock.t;
  std::vector<std::int64_t> starts;
  rr::StepLoop loop(clock, kP);
  std::uint64_t i = 0;
  const auto stats = loop.run(
      [&](std::uint64_t k) {
        EXPECT_EQ(k, i++);
        starts.push_back(clock.t);
        clock.t += 3'000'000 + static_cast<std::int64_t>(k % 7) * 1'000'000;  // 3..9 ms of work
      },
      [] { return false; }, 1000);
  ASSERT_EQ(stats.steps, 1000u);
  EXPECT_EQ(stats.overruns, 0u);
  // Every sleep targets t0 + k * P exactly: lateness of one wake-up is never
  // carried into the next deadline.
  ASSERT_EQ(clock.sleeps.size(), 999u);
  for (std::size_t k = 0; k < clock.sleeps.size(); ++k)
    ASSERT_EQ(clock.sleeps[k], t0 + static_cast<std::int64_t>(k + 1) * kP) << k;
  EXPECT_EQ(starts.front(), t0);
  EXPECT_EQ(starts.back(), t0 + 999 * kP + 80'000);
  EXPECT_EQ(stats.worst_step_ns, 9'000'000);
}

TEST(RobotStepLoop, OverrunIsCountedWithItsDurationAndMissedDeadlinesAreSkipped) {
  FakeClock clock;
  const std::int64_t t0 = clock.t;
  std::vector<rr::Overrun> overruns;
  std::vector<std::int64_t> starts;
  rr::StepLoop loop(clock, kP, [&](const rr::Overrun& o) { overruns.push_back(o); });
  const auto stats = loop.run(
      [&](std::uint64_t k) {
        starts.push_back(clock.t - t0);
        clock.t += k == 3 ? 250'000'000 : 10'000'000;  // step 3 takes 250 ms
      },
      [] { return false; }, 6);
  ASSERT_EQ(overruns.size(), 1u);
  EXPECT_EQ(overruns[0].step, 3u);
  EXPECT_EQ(overruns[0].step_ns, 250'000'000);
  // Step 3 started at 300 ms, ended at 550 ms: 150 ms after its next deadline
  // (400 ms); the deadlines 400 and 500 ms are skipped, step 4 starts at 600.
  EXPECT_EQ(overruns[0].late_ns, 150'000'000);
  EXPECT_EQ(overruns[0].skipped, 2u);
  EXPECT_EQ(stats.overruns, 1u);
  EXPECT_EQ(stats.skipped_deadlines, 2u);
  EXPECT_EQ(stats.worst_overrun_ns, 150'000'000);
  const std::vector<std::int64_t> want = {0, kP, 2 * kP, 3 * kP, 6 * kP, 7 * kP};
  EXPECT_EQ(starts, want);
}

TEST(RobotStepLoop, EndingExactlyOnTheDeadlineIsNoOverrun) {
  FakeClock clock;
  rr::StepLoop loop(clock, kP);
  const auto stats = loop.run([&](std::uint64_t) { clock.t += kP; }, [] { return false; }, 5);
  EXPECT_EQ(stats.overruns, 0u);
  EXPECT_EQ(stats.steps, 5u);
}

TEST(RobotStepLoop, EarlyWakeUpSleepsAgainUntilTheDeadline) {
  FakeClock clock;
  const std::int64_t t0 = clock.t;
  clock.early_wakeups = 3;
  std::vector<std::int64_t> starts;
  rr::StepLoop loop(clock, kP);
  (void)loop.run([&](std::uint64_t) { starts.push_back(clock.t - t0); }, [] { return false; }, 2);
  ASSERT_EQ(starts.size(), 2u);
  EXPECT_EQ(starts[1], kP);  // not before its deadline
  EXPECT_EQ(clock.sleeps.size(), 4u);  // three interrupted sleeps, then the full one
}

TEST(RobotStepLoop, StopIsCheckedAfterEachWakeUp) {
  FakeClock clock;
  bool stop = false;
  int steps = 0;
  // The "signal" arrives during the first sleep: the loop returns without
  // running step 1.
  struct Stopper final : rr::LoopClock {
    FakeClock& c;
    bool& stop;
    Stopper(FakeClock& cc, bool& s) : c(cc), stop(s) {}
    std::int64_t now_ns() override { return c.now_ns(); }
    void sleep_until_ns(std::int64_t t) override {
      c.sleep_until_ns(t);
      stop = true;
    }
  } stopper(clock, stop);
  rr::StepLoop loop2(stopper, kP);
  const auto stats = loop2.run([&](std::uint64_t) { ++steps; }, [&] { return stop; });
  EXPECT_EQ(steps, 1);
  EXPECT_EQ(stats.steps, 1u);
}

TEST(RobotStepLoop, RejectsAZeroPeriod) {
  FakeClock clock;
  EXPECT_THROW(rr::StepLoop(clock, 0), std::invalid_argument);
}
