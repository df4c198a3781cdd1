// One booth's byte dialogue: HELLO, the ID, WORKING for the task duration,
// the judge's verdict, silence when the robot leaves.
#include <gtest/gtest.h>

#include <vector>

#include "fake_tam_port.hpp"
#include "recording_judge.hpp"
#include "tsswarm/experiment/tam_booth.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {
namespace {

using testing::FakeTamPort;
using testing::RecordingJudge;

class Booth : public ::testing::Test {
 protected:
  FakeTamPort port;
  RecordingJudge judge;
  TamBooth booth{2, port, judge, 2.0};
};

TEST_F(Booth, StartsEmptyAndSilent) {
  booth.reset();
  EXPECT_FALSE(booth.uses_count_byte());
  EXPECT_EQ(booth.count_limit(), 0);
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(2), std::nullopt);
  EXPECT_EQ(port.history[2].size(), 1u);  // reset told the TAM to be silent
  EXPECT_FALSE(booth.robot_id());
}

TEST_F(Booth, FullDialogue) {
  booth.reset();
  booth.robot_entered(10.0);
  EXPECT_EQ(booth.state(), BoothState::greeting);
  EXPECT_EQ(port.now(2), TAM_ROBOT_HELLO);
  booth.step(10.5);
  EXPECT_EQ(port.now(2), TAM_ROBOT_HELLO);  // waiting for the ID, however long

  booth.byte_received(42, 11.0);
  EXPECT_EQ(booth.state(), BoothState::working);
  EXPECT_EQ(booth.robot_id(), 42);
  EXPECT_EQ(port.now(2), TAM_ROBOT_WORKING);

  booth.step(12.9);  // 1.9 s after the ID: not yet
  EXPECT_EQ(booth.state(), BoothState::working);
  EXPECT_TRUE(judge.calls.empty());

  booth.step(13.0);
  EXPECT_EQ(booth.state(), BoothState::verdict);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].tam, 2);
  EXPECT_EQ(judge.calls[0].robot, 42);
  EXPECT_DOUBLE_EQ(judge.calls[0].t, 13.0);
  EXPECT_EQ(judge.calls[0].count, -1);  // no count bytes in a Mark I booth
  EXPECT_EQ(port.now(2), TAM_ROBOT_RIGHT);
  EXPECT_EQ(booth.tasks_completed(), 1);

  booth.step(20.0);  // the verdict is given once
  EXPECT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(port.now(2), TAM_ROBOT_RIGHT);

  EXPECT_FALSE(booth.robot_left(21.0));
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(2), std::nullopt);
  EXPECT_FALSE(booth.robot_id());
  EXPECT_EQ(booth.tasks_abandoned(), 0);
}

TEST_F(Booth, TheJudgesByteIsSent) {
  judge.answer = TAM_ROBOT_WRONG;
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(7, 0.1);
  booth.step(2.1);
  EXPECT_EQ(port.now(2), TAM_ROBOT_WRONG);
}

TEST_F(Booth, OnlyTheFirstByteAfterHelloIsTheId) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(5, 0.1);
  booth.byte_received(6, 0.2);  // ignored while working (a count byte means nothing to a Mark I booth)
  booth.byte_received(200, 0.3);
  EXPECT_FALSE(booth.robot_count());
  booth.step(2.1);
  ASSERT_EQ(judge.calls.size(), 1u);
  EXPECT_EQ(judge.calls[0].robot, 5);
  EXPECT_EQ(judge.calls[0].count, -1);
  EXPECT_EQ(booth.bad_count_bytes(), 0);
  booth.byte_received(9, 2.2);  // ignored after the verdict
  EXPECT_EQ(booth.robot_id(), 5);
  EXPECT_EQ(port.now(2), TAM_ROBOT_RIGHT);
}

TEST_F(Booth, BytesWhileEmptyAreIgnored) {
  booth.reset();
  booth.byte_received(5, 0.1);
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(2), std::nullopt);
  booth.robot_entered(0.2);
  EXPECT_EQ(booth.state(), BoothState::greeting);  // the stale byte did not count
}

TEST_F(Booth, TheTaskDurationCountsFromTheId) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(1, 5.0);  // the ID came late
  booth.step(6.9);
  EXPECT_EQ(booth.state(), BoothState::working);
  booth.step(7.0);
  EXPECT_EQ(booth.state(), BoothState::verdict);
}

TEST_F(Booth, StepTimesThatFallJustShortOfTheDurationStillComplete) {
  // The simulator's time is steps * 0.1 s: 43 * 0.1 - 23 * 0.1 < 2.
  const double id_t = 23 * 0.1, done = 43 * 0.1;
  ASSERT_LT(done - id_t, 2.0);
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(1, id_t);
  booth.step(42 * 0.1);
  EXPECT_EQ(booth.state(), BoothState::working);
  booth.step(done);
  EXPECT_EQ(booth.state(), BoothState::verdict);
}

TEST_F(Booth, LeavingWhileWorkingAbandonsTheTask) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(3, 0.1);
  EXPECT_TRUE(booth.robot_left(1.0));
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(2), std::nullopt);
  EXPECT_EQ(booth.tasks_abandoned(), 1);
  booth.step(10.0);
  EXPECT_TRUE(judge.calls.empty());
  EXPECT_EQ(booth.tasks_completed(), 0);
}

TEST_F(Booth, LeavingBeforeTheIdIsNoTask) {
  booth.reset();
  booth.robot_entered(0);
  EXPECT_FALSE(booth.robot_left(0.5));
  EXPECT_EQ(booth.tasks_abandoned(), 0);
  EXPECT_EQ(port.now(2), std::nullopt);
}

TEST_F(Booth, TheDialogueStartsOverForTheNextRobot) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(3, 0.1);
  booth.step(2.1);
  booth.robot_left(3.0);
  booth.robot_entered(4.0);
  EXPECT_EQ(port.now(2), TAM_ROBOT_HELLO);
  booth.byte_received(8, 4.1);
  EXPECT_EQ(booth.robot_id(), 8);
  booth.step(6.1);
  ASSERT_EQ(judge.calls.size(), 2u);
  EXPECT_EQ(judge.calls[1].robot, 8);
}

TEST_F(Booth, AnEntryWithoutALeaveDropsTheDialogueInProgress) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(3, 0.1);
  booth.robot_entered(1.0);  // the "left" report was lost
  EXPECT_EQ(booth.state(), BoothState::greeting);
  EXPECT_EQ(booth.tasks_abandoned(), 1);
  EXPECT_EQ(port.now(2), TAM_ROBOT_HELLO);
  booth.step(5.0);
  EXPECT_TRUE(judge.calls.empty());
}

TEST_F(Booth, LeavingAnEmptyBoothChangesNothing) {
  booth.reset();
  EXPECT_FALSE(booth.robot_left(1.0));
  EXPECT_EQ(booth.state(), BoothState::empty);
}

TEST_F(Booth, ResetEndsADialogue) {
  booth.reset();
  booth.robot_entered(0);
  booth.byte_received(3, 0.1);
  booth.reset();
  EXPECT_EQ(booth.state(), BoothState::empty);
  EXPECT_EQ(port.now(2), std::nullopt);
  booth.step(5.0);
  EXPECT_TRUE(judge.calls.empty());
}

}  // namespace
}  // namespace tsswarm::experiment
