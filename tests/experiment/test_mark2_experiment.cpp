// The Mark II experiment driven by scripted TAM events: DONE after each of
// the first m - 1 tasks of an attempt, RIGHT / WRONG on the whole attempt
// after the m-th, the robot's count byte restarting or correcting its attempt.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "experiment_fixture.hpp"
#include "tsswarm/experiment/mark1_experiment.hpp"
#include "tsswarm/experiment/mark2_experiment.hpp"
#include "tsswarm/experiment/task_draw.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {
namespace {

using testing::ExperimentFixture;
using testing::FakeTamPort;

class Mark2Experiments : public ExperimentFixture<Mark2Experiment> {
 protected:
  // Robot `id`, which has done `cnt` tasks of its attempt (as it believes),
  // performs the task of TAM k, telling the TAM its count byte; returns the
  // verdict it heard.
  std::optional<std::uint8_t> perform(int k, std::uint8_t id, int cnt) { return visit(k, id, cnt); }
  // Performs `tams` as one attempt (counts 0, 1, ...); returns the verdicts.
  std::vector<std::uint8_t> attempt(const std::vector<int>& tams, std::uint8_t id) {
    std::vector<std::uint8_t> v;
    for (std::size_t i = 0; i < tams.size(); ++i) v.push_back(perform(tams[i], id, static_cast<int>(i)).value_or(0));
    return v;
  }
  static std::vector<std::uint8_t> done_then(int m, std::uint8_t last) {
    std::vector<std::uint8_t> v(static_cast<std::size_t>(m - 1), TAM_ROBOT_DONE);
    v.push_back(last);
    return v;
  }
};

TEST_F(Mark2Experiments, DrawsTheSameSecretsAsMarkIForTheSameSeed) {
  for (const int m : {1, 3, 4, 5})
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      FakeTamPort p1, p2;
      Mark1Experiment a(p1);
      Mark2Experiment b(p2);
      a.init(seed, m);
      b.init(seed, m);
      EXPECT_EQ(b.record().hidden_tams, a.record().hidden_tams) << "m " << m << " seed " << seed;
      EXPECT_EQ(b.record().hidden_colours, a.record().hidden_colours) << "m " << m << " seed " << seed;
      EXPECT_EQ(b.record().tam_colours, a.record().tam_colours) << "m " << m << " seed " << seed;
      EXPECT_EQ(p2.colour, p1.colour) << "m " << m << " seed " << seed;
      EXPECT_EQ(b.record().hidden_tams, draw_tasks(seed, m).sequence);
    }
}

TEST_F(Mark2Experiments, InitSetsUpCountingBooths) {
  start(4, 3);
  EXPECT_EQ(exp().tasks(), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_TRUE(exp().booth(k).uses_count_byte());
    EXPECT_EQ(exp().booth(k).count_limit(), 4);
    EXPECT_EQ(exp().booth(k).state(), BoothState::empty);
    EXPECT_EQ(port.now(k), std::nullopt);
  }
  EXPECT_FALSE(exp().finished());
}

TEST_F(Mark2Experiments, DoneForTheFirstTasksThenRightAfterTheHiddenSequence) {
  for (const int m : {1, 3, 4, 5})
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      start(m, seed);
      t_ = 1.0;
      const double right_t = t_ + (m - 1) * (0.2 + 0.2 + 2.0 + 0.5 + 1.0) + 0.2 + 0.2 + 2.0;
      EXPECT_EQ(attempt(exp().record().hidden_tams, 33), done_then(m, TAM_ROBOT_RIGHT))
          << "m " << m << " seed " << seed;
      const auto& r = exp().record();
      EXPECT_EQ(r.tasks_done, m - 1);
      EXPECT_EQ(r.tasks_right, 1);
      EXPECT_EQ(r.tasks_wrong, 0);
      EXPECT_EQ(r.count_disagreements, 0);
      ASSERT_EQ(r.sequences(), 1);
      EXPECT_NEAR(r.sequence_times_s[0], right_t, 1e-9);
      EXPECT_EQ(exp().ledger().progress(33), 0);
      EXPECT_EQ(exp().ledger().sequences(33), 1);
    }
}

TEST_F(Mark2Experiments, ThePartialAttemptIsKeptInTheLedger) {
  start(4, 2);
  EXPECT_EQ(perform(hidden(0), 8, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(3), 8, 1), TAM_ROBOT_DONE);  // no feedback on a wrong task either
  EXPECT_EQ(exp().ledger().attempt(8), (std::vector<int>{hidden(0), hidden(3)}));
}

TEST_F(Mark2Experiments, EveryOtherOrderIsWrong) {
  for (const int m : {3, 4}) {
    start(m, 5);
    std::vector<int> order(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) order[static_cast<std::size_t>(i)] = i;
    int permutations = 0;
    do {
      const bool is_hidden = order == exp().record().hidden_tams;
      EXPECT_EQ(attempt(order, 77), done_then(m, is_hidden ? TAM_ROBOT_RIGHT : TAM_ROBOT_WRONG)) << "m " << m;
      EXPECT_EQ(exp().ledger().progress(77), 0);  // restarted after the verdict either way
      ++permutations;
    } while (std::next_permutation(order.begin(), order.end()));
    const auto& r = exp().record();
    EXPECT_EQ(r.tasks_right, 1) << "m " << m;
    EXPECT_EQ(r.tasks_wrong, permutations - 1) << "m " << m;
    EXPECT_EQ(r.tasks_done, permutations * (m - 1)) << "m " << m;
    EXPECT_EQ(r.sequences(), 1);
    EXPECT_EQ(exp().ledger().sequences(77), 1);
  }
}

TEST_F(Mark2Experiments, RepeatingATaskIsAWrongSequence) {
  start(3, 7);
  EXPECT_EQ(attempt({hidden(0), hidden(0), hidden(0)}, 1), done_then(3, TAM_ROBOT_WRONG));
  EXPECT_EQ(attempt({hidden(0), hidden(1), hidden(1)}, 1), done_then(3, TAM_ROBOT_WRONG));
  EXPECT_EQ(exp().record().tasks_wrong, 2);
}

TEST_F(Mark2Experiments, CountZeroMidAttemptStartsANewAttempt) {
  start(3, 4);
  // The guardians switched candidate: the robot starts over after two tasks.
  EXPECT_EQ(perform(hidden(1), 6, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(0), 6, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(0), 6, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(exp().ledger().attempt(6), std::vector<int>{hidden(0)});
  EXPECT_EQ(perform(hidden(1), 6, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(2), 6, 2), TAM_ROBOT_RIGHT);
  const auto& r = exp().record();
  EXPECT_EQ(r.count_disagreements, 0);  // a restart is the normal Mark II flow
  EXPECT_EQ(r.tasks_wrong, 0);           // the dropped attempt got no verdict
  EXPECT_EQ(r.tasks_right, 1);
  EXPECT_EQ(r.tasks_done, 4);
  EXPECT_EQ(exp().ledger().sequences(6), 1);
}

TEST_F(Mark2Experiments, ALowerCountCutsTheAttempt) {
  start(3, 9);
  // The robot was pushed out after its second task's verdict was decided,
  // so it never heard DONE and does that task again with count 1.
  EXPECT_EQ(perform(hidden(0), 12, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(1), 12, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(1), 12, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(exp().record().count_disagreements, 1);
  EXPECT_EQ(exp().ledger().attempt(12), (std::vector<int>{hidden(0), hidden(1)}));
  EXPECT_EQ(perform(hidden(2), 12, 2), TAM_ROBOT_RIGHT);
  EXPECT_EQ(exp().record().count_disagreements, 1);
  EXPECT_EQ(exp().record().sequences(), 1);
}

TEST_F(Mark2Experiments, ALowerCountCanAlsoDropAWrongTask) {
  start(4, 10);
  EXPECT_EQ(perform(hidden(0), 12, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(3), 12, 1), TAM_ROBOT_DONE);  // the robot believes it never did this one
  EXPECT_EQ(perform(hidden(1), 12, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(exp().ledger().attempt(12), (std::vector<int>{hidden(0), hidden(1)}));
  EXPECT_EQ(perform(hidden(2), 12, 2), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(3), 12, 3), TAM_ROBOT_RIGHT);
  EXPECT_EQ(exp().record().count_disagreements, 1);
}

TEST_F(Mark2Experiments, AHigherCountPadsTheAttemptWithTasksThatNeverMatch) {
  start(3, 11);
  // The TAMs never saw this robot's first two tasks (e.g. a corrupted ID):
  // whatever it did then, the attempt cannot be judged right.
  EXPECT_EQ(perform(hidden(2), 40, 2), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().record().count_disagreements, 1);
  EXPECT_EQ(exp().record().tasks_wrong, 1);
  EXPECT_EQ(exp().ledger().progress(40), 0);
  start(4, 11);
  EXPECT_EQ(perform(hidden(1), 40, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(exp().ledger().attempt(40), (std::vector<int>{RobotLedger::kUnknownTam, hidden(1)}));
  EXPECT_EQ(perform(hidden(2), 40, 2), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(3), 40, 3), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().record().count_disagreements, 1);
  EXPECT_EQ(exp().record().sequences(), 0);
}

TEST_F(Mark2Experiments, RobotsKeepTheirOwnAttempts) {
  start(3, 12);
  EXPECT_EQ(perform(hidden(0), 1, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(1), 2, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(1), 1, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(0), 2, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(perform(hidden(2), 1, 2), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(hidden(2), 2, 2), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().ledger().sequences(1), 1);
  EXPECT_EQ(exp().ledger().sequences(2), 0);
  EXPECT_EQ(exp().record().count_disagreements, 0);
}

TEST_F(Mark2Experiments, FinishedAfterTheTargetSequencesWhicheverRobotsDidThem) {
  start(3, 13, {.task_duration_s = 1.0, .target_sequences = 3});
  const std::vector<int> seq = exp().record().hidden_tams;
  for (const std::uint8_t id : {0, 255, 0}) {
    EXPECT_FALSE(exp().finished());
    EXPECT_EQ(attempt(seq, id), done_then(3, TAM_ROBOT_RIGHT));
  }
  EXPECT_TRUE(exp().finished());
  const auto& r = exp().record();
  ASSERT_EQ(r.sequences(), 3);
  EXPECT_LT(r.sequence_times_s[0], r.sequence_times_s[1]);
  EXPECT_LT(r.sequence_times_s[1], r.sequence_times_s[2]);
  EXPECT_EQ(exp().ledger().sequences(0), 2);
  EXPECT_EQ(exp().ledger().sequences(255), 1);
}

TEST_F(Mark2Experiments, NoVerdictWithoutAValidCountByte) {
  start(3, 14);
  const int k = hidden(0);
  exp().on_robot_entered(k, 1.0);
  exp().on_byte(k, 50, 1.2);
  exp().on_byte(k, tam_robot_count_byte(50, 3), 1.3);  // count = m: ignored
  exp().on_byte(k, tam_robot_count_byte(50, 6), 1.4);
  exp().step(5.0);
  EXPECT_EQ(port.now(k), TAM_ROBOT_WORKING);
  EXPECT_EQ(exp().record().bad_count_bytes, 2);
  exp().on_robot_left(k, 6.0);  // it gives up: abandoned
  exp().step(6.0);
  EXPECT_EQ(exp().record().tasks_abandoned, 1);
  EXPECT_EQ(exp().record().tasks_done + exp().record().tasks_right + exp().record().tasks_wrong, 0);
  EXPECT_EQ(exp().ledger().progress(50), 0);
  t_ = 7.0;
  EXPECT_EQ(perform(k, 50, 0), TAM_ROBOT_DONE);
}

TEST_F(Mark2Experiments, AnEntryWithoutALeaveAbandonsTheTaskInProgress) {
  start(3, 15);
  const int k = hidden(0);
  exp().on_robot_entered(k, 1.0);
  exp().on_byte(k, 50, 1.2);
  exp().on_robot_entered(k, 1.5);
  EXPECT_EQ(exp().record().tasks_abandoned, 1);
}

TEST_F(Mark2Experiments, InitStartsANewRun) {
  start(3, 16);
  perform(hidden(0), 1, 0);
  exp().on_robot_entered(hidden(1), t_);
  exp().on_byte(hidden(1), 1, t_);
  exp().on_byte(hidden(1), 200, t_);
  exp().init(17, 4);
  EXPECT_EQ(exp().tasks(), 4);
  EXPECT_EQ(exp().record().tasks_done, 0);
  EXPECT_EQ(exp().record().bad_count_bytes, 0);
  EXPECT_EQ(exp().ledger().progress(1), 0);
  EXPECT_EQ(exp().booth(hidden(1)).state(), BoothState::empty);
  EXPECT_EQ(exp().record().hidden_tams, draw_tasks(17, 4).sequence);
}

TEST_F(Mark2Experiments, BadSettingsAndTamsAreRejected) {
  EXPECT_THROW(Mark2Experiment(port, {.task_duration_s = 2, .target_sequences = 0}), std::invalid_argument);
  EXPECT_THROW(Mark2Experiment(port, {.task_duration_s = -1, .target_sequences = 10}), std::invalid_argument);
  Mark2Experiment e(port);
  EXPECT_THROW(e.init(1, 0), std::invalid_argument);
  EXPECT_THROW(e.init(1, kMaxTasks + 1), std::invalid_argument);
  e.init(1, 3);
  EXPECT_THROW(e.on_robot_left(3, 0), std::out_of_range);
  EXPECT_THROW(e.on_byte(-1, 0, 0), std::out_of_range);
}

}  // namespace
}  // namespace tsswarm::experiment
