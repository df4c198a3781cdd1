// Per-robot attempts keyed by robot ID.
#include <gtest/gtest.h>

#include "tsswarm/experiment/robot_ledger.hpp"

namespace tsswarm::experiment {
namespace {

TEST(RobotLedger, RobotsAreIndependent) {
  RobotLedger l;
  EXPECT_EQ(l.progress(0), 0);
  EXPECT_TRUE(l.attempt(255).empty());
  l.append(3, 2);
  l.append(3, 0);
  l.append(255, 1);
  EXPECT_EQ(l.attempt(3), (std::vector<int>{2, 0}));
  EXPECT_EQ(l.progress(3), 2);
  EXPECT_EQ(l.progress(255), 1);
  EXPECT_EQ(l.progress(4), 0);
}

TEST(RobotLedger, RestartCountsCompletedSequences) {
  RobotLedger l;
  l.append(9, 1);
  l.restart(9, true);
  EXPECT_EQ(l.progress(9), 0);
  EXPECT_EQ(l.sequences(9), 1);
  l.append(9, 1);
  l.restart(9, false);
  EXPECT_EQ(l.progress(9), 0);
  EXPECT_EQ(l.sequences(9), 1);
  l.clear();
  EXPECT_EQ(l.sequences(9), 0);
}

}  // namespace
}  // namespace tsswarm::experiment
