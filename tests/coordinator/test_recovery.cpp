// A coordinator restarted in the middle of an experiment recovers the run
// from its notebook: the experiment replayed from the seed and the
// step-stamped events is the one that was running, the TAMs get their
// commanded state again and the run goes on to the same results.
#include <gtest/gtest.h>

#include <fstream>

#include "support/fake_rig.hpp"

namespace tsswarm::coordinator::test {
namespace {

TEST(CoordRecovery, ARestartMidRunReplaysTheNotebookAndTheRunGoesOn) {
  Rig rig(test_config(test_dir()));
  EXPECT_FALSE(rig.open());
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  for (const int k : hidden) ASSERT_EQ(rig.do_task(k, 3), TAM_ROBOT_RIGHT);  // sequence 1
  ASSERT_EQ(rig.do_task(hidden[0], 3), TAM_ROBOT_RIGHT);                     // progress 1 of sequence 2
  ASSERT_EQ(rig.do_task(hidden[2], 8), TAM_ROBOT_WRONG);                     // another robot
  // A robot is inside TAM hidden[1], already greeted, when the coordinator dies.
  rig.enter(hidden[1]);
  ASSERT_TRUE(rig.run_until([&] { return rig.tam(hidden[1]).ir_byte == TAM_ROBOT_HELLO; }, 5));
  rig.run(0.3);
  const auto before = rig.c->experiment().record();
  const long long step_before = rig.c->step();
  rig.crash();
  rig.run(2.0);  // away for 2 s; the TAMs keep their state

  const int set_leds_before = rig.tam(0).set_leds + rig.tam(1).set_leds + rig.tam(2).set_leds;
  EXPECT_TRUE(rig.open());
  const auto& after = rig.c->experiment().record();
  EXPECT_EQ(after.hidden_tams, before.hidden_tams);
  EXPECT_EQ(after.sequence_times_s, before.sequence_times_s);
  EXPECT_EQ(after.tasks_right, before.tasks_right);
  EXPECT_EQ(after.tasks_wrong, before.tasks_wrong);
  EXPECT_EQ(rig.c->experiment().ledger().progress(3), 1);
  EXPECT_EQ(rig.c->experiment().ledger().progress(8), 0);
  EXPECT_EQ(rig.c->experiment().booth(hidden[1]).state(), experiment::BoothState::greeting);
  // The clock went on over the 2 s away (200 steps of 10 ms, +-1).
  EXPECT_NEAR(static_cast<double>(rig.c->step() - step_before), 200.0, 2.0);
  const auto resumed = rig.events("coordinator_resumed");
  ASSERT_EQ(resumed.size(), 1u);
  // Measured from the notebook's last line (at most 1 s before the crash).
  EXPECT_GE(resumed[0]["gap_s"].get<double>(), 2.0);
  EXPECT_LE(resumed[0]["gap_s"].get<double>(), 3.01);
  EXPECT_GT(resumed[0]["replayed_events"].get<int>(), 10);

  // The TAMs are told their state again and the run finishes.
  rig.run(1.0);
  EXPECT_GE(rig.tam(0).set_leds + rig.tam(1).set_leds + rig.tam(2).set_leds, set_leds_before + 3);
  EXPECT_EQ(rig.tam(hidden[1]).ir_byte, TAM_ROBOT_HELLO);
  double next_send = rig.t;
  ASSERT_TRUE(rig.run_until(
      [&] {
        if (rig.t >= next_send) {
          rig.robot_sends(hidden[1], 3);
          next_send = rig.t + 0.1;
        }
        return rig.tam(hidden[1]).ir_byte == TAM_ROBOT_RIGHT;
      },
      5));
  rig.leave(hidden[1]);
  rig.run(0.2);
  ASSERT_EQ(rig.do_task(hidden[2], 3), TAM_ROBOT_RIGHT);
  rig.run(0.2);
  ASSERT_TRUE(rig.c->done());
  EXPECT_EQ(rig.c->experiment().record().sequences(), 2);
  std::ifstream in(rig.cfg.results);
  const auto r = nlohmann::json::parse(in);
  EXPECT_EQ(r["task_sequencing"]["sequences"], 2);
  EXPECT_EQ(r["task_sequencing"]["time_to_1_s"], before.sequence_times_s[0]);

  // A second restart of the finished run is refused.
  rig.crash();
  EXPECT_THROW(
      {
        try {
          rig.open();
        } catch (const RecoveryError& e) {
          EXPECT_NE(std::string(e.what()).find("holds a finished run"), std::string::npos) << e.what();
          throw;
        }
      },
      RecoveryError);
}

TEST(CoordRecovery, TwoRestartsInARowReplayToTheSameExperiment) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  ASSERT_EQ(rig.do_task(hidden[0], 1), TAM_ROBOT_RIGHT);
  rig.crash();
  rig.run(0.5);
  ASSERT_TRUE(rig.open());
  rig.run(0.5);
  ASSERT_EQ(rig.do_task(hidden[1], 1), TAM_ROBOT_RIGHT);
  const long long step = rig.c->step();
  rig.crash();
  ASSERT_TRUE(rig.open());
  EXPECT_EQ(rig.c->experiment().ledger().progress(1), 2);
  EXPECT_EQ(rig.c->experiment().record().tasks_right, 2);
  EXPECT_NEAR(static_cast<double>(rig.c->step()), static_cast<double>(step), 2.0);
}

TEST(CoordRecovery, ANotebookOfAnotherExperimentIsRefusedNamingTheKey) {
  auto cfg = test_config(test_dir());
  {
    Rig rig(cfg);
    rig.open();
    ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
    rig.crash();
  }
  cfg.seed = 8;
  Rig rig(cfg);
  try {
    rig.open();
    FAIL() << "no RecoveryError";
  } catch (const RecoveryError& e) {
    EXPECT_NE(std::string(e.what()).find("experiment.seed is 7 in the notebook, 8 here"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(cfg.notebook), std::string::npos);
  }
}

TEST(CoordRecovery, ANotebookStoppedBeforeTheStartJustGoesOnDiscovering) {
  auto cfg = test_config(test_dir());
  Rig rig(cfg);
  rig.tam(2).alive = false;
  rig.xbee.nodes.pop_back();
  rig.open();
  rig.run(1.0);
  rig.c->stop(rig.t, rig.wall0 + rig.t);
  rig.crash();
  rig.tam(2).alive = true;
  rig.xbee.nodes.push_back({rig.tam(2).address, rig.tam(2).ni});
  EXPECT_FALSE(rig.open());
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 10));
  EXPECT_EQ(rig.notebook_lines()[0]["kind"], "header");
  int headers = 0;
  for (const auto& l : rig.notebook_lines()) headers += l.value("kind", "") == "header" ? 1 : 0;
  EXPECT_EQ(headers, 1);
}

}  // namespace
}  // namespace tsswarm::coordinator::test
