// Headless Mark I scenarios (label scenario): whole runs of the thesis's
// Mark I_3 setting through run_experiment — the real controller, the TAM
// experiment over the simulated IR link, the realistic sensor models — with
// the chain monitor checking the §3.3 invariants at every step.
#include <gtest/gtest.h>

#include <sstream>

#include "scenario_run.hpp"

namespace tsswarm::app {
namespace {

using testing::run_scenario;

void expect_invariants(const TaskSequencingReport& r, double cap_s) {
  ASSERT_TRUE(r.invariants.has_value());
  const auto& inv = *r.invariants;
  EXPECT_GT(inv.steps_checked, 0);
  EXPECT_LE(inv.steps_checked, static_cast<long long>(cap_s * 10) + 1);
  EXPECT_EQ(inv.two_tails_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.two_guardians_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.contradicting_steps, 0) << inv.first_violation;
}

// Seed 2, the default of experiments/mark1-3.toml (the README's main job):
// the chain is built and the swarm completes correct sequences; all 10
// within the cap.
TEST(Mark1Scenario, FixedSeedBuildsTheChainAndCompletesSequences) {
  const auto r = run_scenario("mark1-3.toml", 2, 0.05, 2400);
  ASSERT_TRUE(r.chain_complete_s.has_value()) << r.failure_cause.value_or("");
  EXPECT_GT(*r.chain_complete_s, 0.0);
  ASSERT_GE(r.sequences(), 1) << r.failure_cause.value_or("");
  EXPECT_GT(r.sequence_times_s.front(), *r.chain_complete_s - 200.0);  // not before guardians existed
  EXPECT_TRUE(r.success) << r.failure_cause.value_or("");
  EXPECT_EQ(r.sequences(), 10);
  ASSERT_TRUE(r.chain_members.has_value());
  EXPECT_GE(*r.chain_members, 5);   // 3 guardians + links
  EXPECT_LT(*r.chain_members, 20);  // some runners left to run the sequence
  EXPECT_FALSE(r.failure_cause.has_value());
  EXPECT_GT(r.tasks_wrong, 1);  // the two negative guardians at least
  expect_invariants(r, 2400);
}

// Long runs at the acceptance's 20 % packet loss: whatever their outcome, one
// tail per branch, one guardian per task and no confident guardian that
// contradicts the hidden sequence, at every step.
TEST(Mark1Scenario, InvariantsHoldAtEveryStepOfLongRuns) {
  for (const std::uint64_t seed : {1u, 3u}) {
    SCOPED_TRACE(seed);
    const auto r = run_scenario("mark1-3.toml", seed, 0.20, 2400);
    expect_invariants(r, 2400);
    if (!r.success) {
      EXPECT_TRUE(r.failure_cause.has_value());
    }
  }
}

}  // namespace
}  // namespace tsswarm::app
