// The Mark I experiment driven by scripted TAM events: right / wrong after
// each task, progress per robot ID, cyclic restart, counting sequences.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "experiment_fixture.hpp"
#include "tsswarm/experiment/mark1_experiment.hpp"
#include "tsswarm/experiment/task_draw.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {
namespace {

using testing::ExperimentFixture;
using testing::FakeTamPort;

class Mark1Experiments : public ExperimentFixture<Mark1Experiment> {
 protected:
  // A TAM that is not the i-th of the hidden sequence.
  int other_than(int i) const { return (hidden(i) + 1) % exp_->tasks(); }

  // Robot `id` performs the task of TAM k; returns the verdict it heard.
  std::optional<std::uint8_t> perform(int k, std::uint8_t id) { return visit(k, id, std::nullopt); }
};

TEST_F(Mark1Experiments, InitShowsTheDrawnColoursAndSilencesEveryTam) {
  start(4, 9);
  const TaskDraw d = draw_tasks(9, 4);
  const auto& r = exp().record();
  EXPECT_EQ(r.hidden_tams, d.sequence);
  EXPECT_EQ(r.tam_colours, d.tam_colours);
  ASSERT_EQ(port.colour.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(port.colour[k], d.tam_colours[static_cast<std::size_t>(k)]);
    EXPECT_EQ(port.now(k), std::nullopt);
    EXPECT_EQ(port.history[k].size(), 1u);
    EXPECT_EQ(exp().booth(k).state(), BoothState::empty);
  }
  ASSERT_EQ(r.hidden_colours.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(r.hidden_colours[static_cast<std::size_t>(i)], d.tam_colours[static_cast<std::size_t>(hidden(i))]);
  EXPECT_EQ(r.sequences(), 0);
  EXPECT_FALSE(exp().finished());
}

TEST_F(Mark1Experiments, RightExactlyAtTheNextTaskOfTheSequenceForEveryPosition) {
  for (const int m : {3, 4, 5})
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      start(m, seed);
      const std::uint8_t id = 17;
      for (int pos = 0; pos < m; ++pos) {
        // Every wrong TAM at this position, then the right one.
        for (int k = 0; k < m; ++k) {
          if (k == hidden(pos)) continue;
          EXPECT_EQ(perform(k, id), TAM_ROBOT_WRONG) << "m " << m << " seed " << seed << " pos " << pos;
          EXPECT_EQ(exp().ledger().progress(id), pos);  // wrong leaves the progress unchanged
        }
        EXPECT_EQ(perform(hidden(pos), id), TAM_ROBOT_RIGHT) << "m " << m << " seed " << seed << " pos " << pos;
        EXPECT_EQ(exp().ledger().progress(id), (pos + 1) % m);
      }
      EXPECT_EQ(exp().record().tasks_right, m);
      EXPECT_EQ(exp().record().tasks_wrong, m * (m - 1));
      EXPECT_EQ(exp().record().sequences(), 1);
    }
}

TEST_F(Mark1Experiments, RepeatingADoneTaskIsWrong) {
  start(3);
  EXPECT_EQ(perform(hidden(0), 1), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(hidden(0), 1), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().ledger().progress(1), 1);
}

TEST_F(Mark1Experiments, SequencesRestartCyclicallyAndAreTimed) {
  start(3, 4, {.task_duration_s = 2.0, .target_sequences = 3});
  std::vector<double> expected;
  for (int seq = 0; seq < 3; ++seq) {
    EXPECT_FALSE(exp().finished());
    for (int pos = 0; pos < 3; ++pos) {
      const double verdict_t = t_ + 0.2 + 2.0;
      EXPECT_EQ(perform(hidden(pos), 200), TAM_ROBOT_RIGHT);
      if (pos == 2) expected.push_back(verdict_t);
    }
    EXPECT_EQ(exp().ledger().progress(200), 0);
    EXPECT_EQ(exp().ledger().sequences(200), seq + 1);
  }
  EXPECT_TRUE(exp().finished());
  ASSERT_EQ(exp().record().sequence_times_s.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(exp().record().sequence_times_s[i], expected[i]);
  EXPECT_LT(exp().record().sequence_times_s[0], exp().record().sequence_times_s[1]);
}

TEST_F(Mark1Experiments, AWrongTaskInTheMiddleDoesNotResetTheProgress) {
  start(4, 2);
  EXPECT_EQ(perform(hidden(0), 5), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(hidden(1), 5), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(other_than(2), 5), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().ledger().progress(5), 2);
  EXPECT_EQ(perform(hidden(2), 5), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(hidden(3), 5), TAM_ROBOT_RIGHT);
  EXPECT_EQ(exp().record().sequences(), 1);
  EXPECT_EQ(exp().record().tasks_wrong, 1);
}

TEST_F(Mark1Experiments, SequencesOfDifferentRobotsAllCount) {
  start(3, 6, {.task_duration_s = 1.0, .target_sequences = 2});
  for (const std::uint8_t id : {0, 255}) {
    EXPECT_FALSE(exp().finished());
    for (int pos = 0; pos < 3; ++pos) EXPECT_EQ(perform(hidden(pos), id), TAM_ROBOT_RIGHT);
  }
  EXPECT_TRUE(exp().finished());
  EXPECT_EQ(exp().ledger().sequences(0), 1);
  EXPECT_EQ(exp().ledger().sequences(255), 1);
}

TEST_F(Mark1Experiments, TwoRobotsInterleaveWithTheirOwnProgress) {
  start(3, 8);
  const int a = hidden(0), b = hidden(1);
  // Robot 1 enters the first task's TAM, robot 2 (which has done the first
  // task already) the second's, at the same time.
  EXPECT_EQ(perform(a, 2), TAM_ROBOT_RIGHT);
  exp().on_robot_entered(a, 10.0);
  exp().on_robot_entered(b, 10.0);
  exp().step(10.0);
  exp().on_byte(b, 2, 10.1);
  exp().on_byte(a, 1, 10.2);
  exp().step(10.2);
  EXPECT_EQ(port.now(a), TAM_ROBOT_WORKING);
  EXPECT_EQ(port.now(b), TAM_ROBOT_WORKING);
  exp().step(12.1);
  EXPECT_EQ(port.now(b), TAM_ROBOT_RIGHT);    // robot 2's second task
  EXPECT_EQ(port.now(a), TAM_ROBOT_WORKING);  // robot 1 got its ID in later
  exp().step(12.2);
  EXPECT_EQ(port.now(a), TAM_ROBOT_RIGHT);    // robot 1's first task
  EXPECT_EQ(exp().ledger().progress(1), 1);
  EXPECT_EQ(exp().ledger().progress(2), 2);
  exp().on_robot_left(a, 13.0);
  exp().on_robot_left(b, 13.0);
  t_ = 14.0;
  // Robot 1 now at the second task is right; robot 2 there again is wrong.
  EXPECT_EQ(perform(b, 1), TAM_ROBOT_RIGHT);
  EXPECT_EQ(perform(b, 2), TAM_ROBOT_WRONG);
  EXPECT_EQ(exp().record().sequences(), 0);
}

TEST_F(Mark1Experiments, ARobotLeavingEarlyHasNotPerformedTheTask) {
  start(3, 3);
  const int k = hidden(0);
  exp().on_robot_entered(k, 1.0);
  exp().on_byte(k, 4, 1.2);
  exp().step(2.0);
  exp().on_robot_left(k, 2.5);  // 1.3 s of the 2 s task
  exp().step(2.5);
  EXPECT_EQ(port.now(k), std::nullopt);
  exp().step(10.0);
  EXPECT_EQ(port.now(k), std::nullopt);
  EXPECT_EQ(exp().ledger().progress(4), 0);
  EXPECT_EQ(exp().record().tasks_right + exp().record().tasks_wrong, 0);
  EXPECT_EQ(exp().record().tasks_abandoned, 1);
  // Back in, it does the task properly.
  t_ = 11.0;
  EXPECT_EQ(perform(k, 4), TAM_ROBOT_RIGHT);
  EXPECT_EQ(exp().ledger().progress(4), 1);
}

TEST_F(Mark1Experiments, BytesInTheWrongStateAreIgnored) {
  start(3, 3);
  const int k = hidden(0);
  exp().on_byte(k, 9, 0.5);  // nobody inside
  exp().step(0.5);
  EXPECT_EQ(port.now(k), std::nullopt);
  exp().on_robot_entered(k, 1.0);
  exp().on_byte(k, 9, 1.1);
  exp().on_byte(k, 10, 1.2);  // while working: not a new ID
  exp().step(3.05);
  EXPECT_EQ(port.now(k), TAM_ROBOT_WORKING);
  exp().step(3.1);
  EXPECT_EQ(port.now(k), TAM_ROBOT_RIGHT);
  exp().on_byte(k, 10, 3.2);  // after the verdict
  exp().step(6.0);
  EXPECT_EQ(port.now(k), TAM_ROBOT_RIGHT);
  EXPECT_EQ(exp().ledger().progress(9), 1);
  EXPECT_EQ(exp().ledger().progress(10), 0);
  EXPECT_EQ(exp().record().tasks_right, 1);
}

TEST_F(Mark1Experiments, SameSeedSameSecretsDifferentSeedsDiffer) {
  FakeTamPort port2;
  Mark1Experiment a(port), b(port2);
  a.init(77, 4);
  b.init(77, 4);
  EXPECT_EQ(a.record().hidden_tams, b.record().hidden_tams);
  EXPECT_EQ(a.record().tam_colours, b.record().tam_colours);
  EXPECT_EQ(port.colour, port2.colour);
  std::set<std::vector<int>> sequences;
  std::set<std::vector<hal::Colour>> colours;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    a.init(seed, 3);
    sequences.insert(a.record().hidden_tams);
    colours.insert(a.record().hidden_colours);
  }
  EXPECT_EQ(sequences.size(), 6u);
  EXPECT_EQ(colours.size(), 6u);
}

TEST_F(Mark1Experiments, InitStartsANewRun) {
  start(3, 5);
  perform(hidden(0), 1);
  exp().on_robot_entered(hidden(1), t_);
  exp().init(6, 3);
  EXPECT_EQ(exp().record().tasks_right, 0);
  EXPECT_EQ(exp().ledger().progress(1), 0);
  EXPECT_EQ(exp().booth(0).state(), BoothState::empty);
  EXPECT_EQ(exp().record().hidden_tams, draw_tasks(6, 3).sequence);
}

TEST_F(Mark1Experiments, BadSettingsAndTamsAreRejected) {
  EXPECT_THROW(Mark1Experiment(port, {.task_duration_s = 2, .target_sequences = 0}), std::invalid_argument);
  EXPECT_THROW(Mark1Experiment(port, {.task_duration_s = -1, .target_sequences = 10}), std::invalid_argument);
  Mark1Experiment e(port);
  EXPECT_THROW(e.init(1, 0), std::invalid_argument);
  EXPECT_THROW(e.init(1, kMaxTasks + 1), std::invalid_argument);
  e.init(1, 3);
  EXPECT_THROW(e.on_robot_entered(3, 0), std::out_of_range);
  EXPECT_THROW(e.on_byte(-1, 0, 0), std::out_of_range);
}

TEST_F(Mark1Experiments, CountBytesMeanNothingToMarkI) {
  start(3, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(exp().booth(k).uses_count_byte());
    EXPECT_EQ(exp().booth(k).count_limit(), 0);
  }
  const int k = hidden(0);
  exp().on_robot_entered(k, 1.0);
  exp().on_byte(k, 9, 1.1);
  exp().on_byte(k, tam_robot_count_byte(9, 5), 1.2);  // would be a bad count in Mark II
  exp().step(3.1);
  EXPECT_EQ(port.now(k), TAM_ROBOT_RIGHT);  // the verdict did not wait for a count
  EXPECT_EQ(perform(other_than(1), 9), TAM_ROBOT_WRONG);
  const auto& r = exp().record();
  EXPECT_EQ(r.tasks_done, 0);
  EXPECT_EQ(r.count_disagreements, 0);
  EXPECT_EQ(r.bad_count_bytes, 0);
}

TEST_F(Mark1Experiments, UnitTargetFinishesAtTheFirstSequence) {
  start(3, 1, {.task_duration_s = 0.5, .target_sequences = 1});
  for (int pos = 0; pos < 3; ++pos) perform(hidden(pos), 3);
  EXPECT_TRUE(exp().finished());
}

}  // namespace
}  // namespace tsswarm::experiment
