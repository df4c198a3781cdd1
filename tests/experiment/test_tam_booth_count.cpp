// A Mark II booth: after the ID it waits for the robot's count byte too; the
// verdict needs both the task duration and a valid count.
#include <gtest/gtest.h>

#include <stdexcept>

#include "fake_tam_port.hpp"
#include "recording_judge.hpp"
#include "tsswarm/experiment/tam_booth.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {
namespace {

using testing::FakeTamPort;
using testing::RecordingJudge;

class CountBooth : public ::testing::Test {
 protected:
  void SetUp() override { booth.reset(); }
  // The robot `id` is inside and its ID came in at `t`.
  void enter_with_id(std::uint8_t id, double t) {
    booth.robot_entered(t - 0.2);
    booth.byte_received(id, t);
    ASSERT_EQ(booth.state(), BoothState::working);
    ASSERT_EQ(port.now(1), TAM_ROBOT_WORKING);
  }
  static std::uint8_t count_byte(std::uint8_t id, int cnt) {
    return tam_robot_count_byte(id, static_cast<std::uint8_t>(cnt));
  }

  FakeTamPort port;
  RecordingJudge judge;
  TamBooth booth{1, port, judge, 2.0, 3};  // m = 3: counts 0..2
};

TEST_F(CountBooth, UsesCountBytes) {
  EXPECT_TRUE(booth.uses_count_byte());
  EXPECT_EQ(booth.count_limit(), 3);
  EXPECT_FALSE(booth.robot_count());
}

TEST_F(CountBooth, TheVerdictWaitsForTheCount) {
  enter_with_id(42, 1.0);
  booth.step(3.0);  // the task duration has elapsed, but no count yet
  booth.step(5.0);
  EXPECT_EQ(booth.state(), BoothState::working);
  EXPECT_TRUE(judge.calls.empty());
  EXPECT_EQ(port.now(1), TAM_ROBOT_WORKING);
  booth.byte_received(count_byte(42, 1), 5.3);
  EXPECT_EQ(booth.robot_count(), 1);
  EXPECT_EQ(booth.state(), BoothState::working);  // decided at the next step
  booth.step(5.3);
  EXPECT_EQ(booth.state(), BoothState::verdict);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].tam, 1);
  EXPECT_EQ(judge.calls[0].robot, 42);
  EXPECT_EQ(judge.calls[0].count, 1);
  EXPECT_DOUBLE_EQ(judge.calls[0].t, 5.3);
  EXPECT_EQ(port.now(1), TAM_ROBOT_RIGHT);
  EXPECT_EQ(booth.tasks_completed(), 1);
  EXPECT_FALSE(booth.robot_left(6.0));
  EXPECT_FALSE(booth.robot_count());
}

TEST_F(CountBooth, AnEarlyCountStillWaitsForTheTaskDuration) {
  enter_with_id(7, 1.0);
  booth.byte_received(count_byte(7, 0), 1.1);
  booth.step(2.9);
  EXPECT_EQ(booth.state(), BoothState::working);
  booth.step(3.0);
  EXPECT_EQ(booth.state(), BoothState::verdict);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].count, 0);
}

TEST_F(CountBooth, StaleIdBytesAreIgnored) {
  enter_with_id(9, 1.0);
  for (int i = 0; i < 5; ++i) booth.byte_received(9, 1.1 + 0.1 * i);  // the ID still in flight
  EXPECT_FALSE(booth.robot_count());
  EXPECT_EQ(booth.bad_count_bytes(), 0);
  booth.byte_received(count_byte(9, 2), 1.7);
  booth.byte_received(9, 1.8);  // and after the count
  EXPECT_EQ(booth.robot_count(), 2);
  booth.step(3.0);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].robot, 9);
  EXPECT_EQ(judge.calls[0].count, 2);
}

TEST_F(CountBooth, InvalidCountsAreIgnoredAndCounted) {
  enter_with_id(200, 1.0);
  booth.byte_received(count_byte(200, 3), 1.1);    // count = m
  booth.byte_received(count_byte(200, 254), 1.2);  // the byte just below the ID
  EXPECT_FALSE(booth.robot_count());
  EXPECT_EQ(booth.bad_count_bytes(), 2);
  booth.step(4.0);
  EXPECT_EQ(booth.state(), BoothState::working);
  EXPECT_TRUE(judge.calls.empty());
  booth.byte_received(count_byte(200, 2), 4.1);  // a valid one after all
  booth.step(4.1);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].count, 2);
  EXPECT_EQ(booth.bad_count_bytes(), 2);
}

TEST_F(CountBooth, OnlyTheFirstValidCountCounts) {
  enter_with_id(5, 1.0);
  booth.byte_received(count_byte(5, 1), 1.1);
  booth.byte_received(count_byte(5, 0), 1.2);
  booth.byte_received(count_byte(5, 7), 1.3);  // ignored once the count is in, not even counted as bad
  booth.step(3.0);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].count, 1);
  EXPECT_EQ(booth.bad_count_bytes(), 0);
  booth.byte_received(count_byte(5, 2), 3.1);  // after the verdict
  EXPECT_EQ(booth.robot_count(), 1);
  EXPECT_EQ(judge.calls.size(), 1u);
}

TEST_F(CountBooth, CountsWrapAroundTheTopIds) {
  enter_with_id(255, 1.0);
  booth.byte_received(0, 1.1);  // 255 + 1 + 0 = 256 = 0
  EXPECT_EQ(booth.robot_count(), 0);
}

TEST_F(CountBooth, LeavingBeforeTheCountCameIsAbandoned) {
  enter_with_id(3, 1.0);
  booth.step(3.5);  // the duration is long past
  EXPECT_TRUE(booth.robot_left(4.0));
  EXPECT_EQ(booth.tasks_abandoned(), 1);
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(1), std::nullopt);
  booth.step(10.0);
  EXPECT_TRUE(judge.calls.empty());
  EXPECT_EQ(booth.tasks_completed(), 0);
}

TEST_F(CountBooth, LeavingWithTheCountButBeforeTheDurationIsAbandoned) {
  enter_with_id(3, 1.0);
  booth.byte_received(count_byte(3, 1), 1.1);
  EXPECT_TRUE(booth.robot_left(2.0));
  EXPECT_FALSE(booth.robot_count());
  booth.step(10.0);
  EXPECT_TRUE(judge.calls.empty());
}

TEST_F(CountBooth, EachVisitNeedsItsOwnCount) {
  enter_with_id(3, 1.0);
  booth.byte_received(count_byte(3, 2), 1.1);
  booth.step(3.0);
  booth.robot_left(3.5);
  enter_with_id(3, 5.0);  // the same robot again
  EXPECT_FALSE(booth.robot_count());
  booth.step(7.0);
  EXPECT_EQ(judge.calls.size(), 1u);  // no count this visit yet
  booth.byte_received(count_byte(3, 0), 7.1);
  booth.step(7.1);
  ASSERT_EQ(judge.calls.size(), 2u);
  EXPECT_EQ(judge.calls[1].count, 0);
}

TEST_F(CountBooth, AnEntryWithoutALeaveDropsTheCount) {
  enter_with_id(3, 1.0);
  booth.byte_received(count_byte(3, 1), 1.1);
  booth.robot_entered(1.5);  // the "left" report was lost
  EXPECT_EQ(booth.tasks_abandoned(), 1);
  EXPECT_FALSE(booth.robot_count());
  EXPECT_EQ(port.now(1), TAM_ROBOT_HELLO);
  booth.byte_received(3, 1.6);  // the ID again
  booth.step(3.6);
  EXPECT_TRUE(judge.calls.empty());  // waits for a fresh count
}

TEST_F(CountBooth, ResetForgetsTheCountAndTheBadBytes) {
  enter_with_id(3, 1.0);
  booth.byte_received(count_byte(3, 5), 1.1);
  booth.byte_received(count_byte(3, 1), 1.2);
  booth.reset();
  EXPECT_FALSE(booth.robot_count());
  EXPECT_EQ(booth.bad_count_bytes(), 0);
  EXPECT_EQ(booth.state(), BoothState::empty);
}

TEST(CountBoothLimits, OneTaskAcceptsOnlyCountZero) {
  FakeTamPort port;
  RecordingJudge judge;
  TamBooth booth{0, port, judge, 1.0, 1};
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(10, 0.1);
  booth.byte_received(tam_robot_count_byte(10, 1), 0.2);
  EXPECT_EQ(booth.bad_count_bytes(), 1);
  booth.byte_received(tam_robot_count_byte(10, 0), 0.3);
  booth.step(1.1);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].count, 0);
}

TEST(CountBoothLimits, ANegativeLimitIsRejected) {
  FakeTamPort port;
  RecordingJudge judge;
  EXPECT_THROW(TamBooth(0, port, judge, 2.0, -1), std::invalid_argument);
  EXPECT_NO_THROW(TamBooth(0, port, judge, 2.0, 0));
}

}  // namespace
}  // namespace tsswarm::experiment
