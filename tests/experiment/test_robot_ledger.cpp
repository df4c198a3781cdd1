// Per-robot attempts keyed by robot ID.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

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

TEST(RobotLedger, ResizeCutsOrPadsWithUnknownTasks) {
  RobotLedger l;
  l.append(7, 2);
  l.append(7, 0);
  l.append(7, 1);
  l.resize(7, 1);
  EXPECT_EQ(l.attempt(7), std::vector<int>{2});
  l.resize(7, 3);
  EXPECT_EQ(l.attempt(7), (std::vector<int>{2, RobotLedger::kUnknownTam, RobotLedger::kUnknownTam}));
  EXPECT_LT(RobotLedger::kUnknownTam, 0);  // never a TAM index
  l.resize(7, 0);
  EXPECT_EQ(l.progress(7), 0);
  EXPECT_EQ(l.progress(8), 0);
  EXPECT_THROW(l.resize(7, -1), std::invalid_argument);
}

}  // namespace
}  // namespace tsswarm::experiment
