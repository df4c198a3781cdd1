// Headless Mark II scenarios (label scenario): whole runs of the thesis's
// Mark II_3 setting through run_experiment — the real controller (variant
// mark2), the Mark II TAM experiment over the simulated IR link, the
// realistic sensor models — with the chain monitor checking at every step:
// one tail per branch, one guardian per task, at most one leader, unique
// labels, guardians never more than one switch apart and agreeing again on
// the candidate within the bound after a switch.
#include <gtest/gtest.h>


#include "scenario_run.hpp"
#include "tsswarm/controller/mark2_search.hpp"

namespace tsswarm::app {
namespace {

using testing::run_scenario;

void expect_invariants(const TaskSequencingReport& r) {
  ASSERT_TRUE(r.invariants.has_value());
  const auto& inv = *r.invariants;
  EXPECT_GT(inv.steps_checked, 0);
  EXPECT_EQ(inv.two_tails_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.two_guardians_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.two_leaders_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.duplicate_label_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.candidate_split_steps, 0) << inv.first_violation;
  EXPECT_EQ(inv.slow_agreement_steps, 0) << inv.first_violation;
  EXPECT_TRUE(inv.ok());
}

// Seed 1 of experiments/mark2-3.toml: the three branches close into a loop,
// the guardians elect a leader and label themselves, the search visits the
// candidates 0, 1, ... in order up to the hidden sequence and stops there,
// and the swarm completes its 10 sequences.
TEST(Mark2Scenario, FixedSeedElectsSearchesAndCompletesSequences) {
  const auto r = run_scenario("mark2-3.toml", 1, 0.05, 6000);
  ASSERT_TRUE(r.mark2.has_value());
  const auto& m = *r.mark2;
  ASSERT_TRUE(m.loop_closed_s.has_value()) << r.failure_cause.value_or("");
  ASSERT_TRUE(m.labelled_s.has_value()) << r.failure_cause.value_or("");
  EXPECT_GE(*m.labelled_s, *m.loop_closed_s);
  EXPECT_EQ(m.branch_sizes.size(), 3u);
  for (const int n : m.branch_sizes) EXPECT_GE(n, 1);
  ASSERT_GE(m.hidden_upi, 0);
  ASSERT_LT(m.hidden_upi, controller::mark2::factorial(3));
  // The search stopped exactly at the hidden candidate, having visited
  // 0..hidden and nothing beyond.
  EXPECT_EQ(m.final_upi, m.hidden_upi);
  EXPECT_EQ(m.candidates_tested, m.hidden_upi + 1);
  ASSERT_TRUE(m.solved_s.has_value());
  EXPECT_GT(*m.solved_s, *m.labelled_s);
  // One wrong verdict per candidate before the hidden one at least (several
  // runners may finish the same wrong candidate), none after.
  EXPECT_GE(r.tasks_wrong, m.hidden_upi);
  ASSERT_TRUE(r.success) << r.failure_cause.value_or("");
  EXPECT_EQ(r.sequences(), 10);
  EXPECT_GE(r.sequence_times_s.front(), *m.labelled_s);
  EXPECT_LE(m.longest_disagreement_s, m.agreement_bound_s);
  expect_invariants(r);
}

// At the acceptance's 20 % packet loss, whatever the outcome, the invariants
// hold at every step and an unsuccessful run says why.
TEST(Mark2Scenario, InvariantsHoldAtTwentyPercentLoss) {
  for (const std::uint64_t seed : {2u, 3u}) {
    SCOPED_TRACE(seed);
    const auto r = run_scenario("mark2-3.toml", seed, 0.20, 3000);
    expect_invariants(r);
    if (!r.success) {
      EXPECT_TRUE(r.failure_cause.has_value());
    }
  }
}

}  // namespace
}  // namespace tsswarm::app
