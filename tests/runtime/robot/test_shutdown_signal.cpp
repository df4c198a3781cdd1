// SIGTERM / SIGINT set the stop flag (and nothing else); the real loop on
// the monotonic clock stops at its next check.
#include <csignal>

#include <gtest/gtest.h>

#include "tsswarm/runtime/robot/shutdown_signal.hpp"
#include "tsswarm/runtime/robot/step_loop.hpp"

namespace rr = tsswarm::runtime::robot;

TEST(RobotShutdown, SigtermAndSigintSetTheFlag) {
  rr::install_shutdown_handlers();
  rr::reset_shutdown_flag();
  EXPECT_FALSE(rr::shutdown_requested());
  ASSERT_EQ(std::raise(SIGTERM), 0);
  EXPECT_TRUE(rr::shutdown_requested());
  EXPECT_EQ(rr::shutdown_signal(), SIGTERM);
  rr::reset_shutdown_flag();
  ASSERT_EQ(std::raise(SIGINT), 0);
  EXPECT_TRUE(rr::shutdown_requested());
  EXPECT_EQ(rr::shutdown_signal(), SIGINT);
  rr::reset_shutdown_flag();
}

TEST(RobotShutdown, RealLoopStopsAtTheSignal) {
  rr::install_shutdown_handlers();
  rr::reset_shutdown_flag();
  rr::MonotonicClock clock;
  rr::StepLoop loop(clock, 1'000'000);  // 1 ms, to keep the test short
  const auto stats = loop.run(
      [](std::uint64_t k) {
        if (k == 4) std::raise(SIGTERM);
      },
      [] { return rr::shutdown_requested(); }, 1000);
  EXPECT_EQ(stats.steps, 5u);
  rr::reset_shutdown_flag();
}
