// The run's secrets drawn from the seed: the hidden order and the TAM
// colours are permutations, reproducible, and every permutation occurs.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tsswarm/experiment/task_draw.hpp"

namespace tsswarm::experiment {
namespace {

std::vector<hal::Colour> first_task_colours(int m) {
  return {kTaskColours.begin(), kTaskColours.begin() + m};
}

TEST(TaskDraw, SequenceAndColoursArePermutations) {
  for (int m = 1; m <= kMaxTasks; ++m)
    for (std::uint64_t seed = 0; seed < 50; ++seed) {
      const TaskDraw d = draw_tasks(seed, m);
      std::vector<int> seq = d.sequence;
      std::sort(seq.begin(), seq.end());
      std::vector<int> ids(static_cast<std::size_t>(m));
      for (int i = 0; i < m; ++i) ids[static_cast<std::size_t>(i)] = i;
      EXPECT_EQ(seq, ids) << "m " << m << " seed " << seed;
      std::vector<hal::Colour> colours = d.tam_colours;
      std::sort(colours.begin(), colours.end());
      EXPECT_EQ(colours, first_task_colours(m)) << "m " << m << " seed " << seed;
    }
}

TEST(TaskDraw, TaskColoursAreNotRoleColours) {
  for (const auto c : kTaskColours) {
    EXPECT_NE(c, hal::Colour::off);
    EXPECT_NE(c, hal::Colour::cyan);
    EXPECT_NE(c, hal::Colour::yellow);
    EXPECT_NE(c, hal::Colour::magenta);
  }
  EXPECT_EQ(first_task_colours(3), (std::vector{hal::Colour::red, hal::Colour::green, hal::Colour::blue}));
  EXPECT_EQ(kTaskColours[3], hal::Colour::orange);
}

TEST(TaskDraw, SameSeedSameDraw) {
  for (std::uint64_t seed : {0ull, 1ull, 7ull, 123456789ull, ~0ull}) {
    const TaskDraw a = draw_tasks(seed, 4), b = draw_tasks(seed, 4);
    EXPECT_EQ(a.sequence, b.sequence);
    EXPECT_EQ(a.tam_colours, b.tam_colours);
  }
}

TEST(TaskDraw, DifferentSeedsGiveDifferentDraws) {
  // Two different seeds agree on both permutations of m = 5 with
  // probability 1 / 120^2; neighbouring seeds must not be correlated.
  int same = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const TaskDraw a = draw_tasks(seed, 5), b = draw_tasks(seed + 1, 5);
    same += a.sequence == b.sequence && a.tam_colours == b.tam_colours;
  }
  EXPECT_LE(same, 1);
}

TEST(TaskDraw, EveryPermutationOccursAboutEquallyOften) {
  for (const int m : {3, 4}) {
    std::map<std::vector<int>, int> sequences;
    std::map<std::vector<hal::Colour>, int> colourings;
    const int seeds = 6000;
    for (int s = 0; s < seeds; ++s) {
      const TaskDraw d = draw_tasks(static_cast<std::uint64_t>(s), m);
      ++sequences[d.sequence];
      ++colourings[d.tam_colours];
    }
    const int perms = m == 3 ? 6 : 24;
    ASSERT_EQ(static_cast<int>(sequences.size()), perms) << "m " << m;
    ASSERT_EQ(static_cast<int>(colourings.size()), perms) << "m " << m;
    // Expected count seeds / perms (1000 or 250); allow +-25 %, far beyond
    // the binomial spread (about 4 and 6 standard deviations).
    const double expected = static_cast<double>(seeds) / perms;
    for (const auto& [p, n] : sequences) {
      EXPECT_GT(n, 0.75 * expected);
      EXPECT_LT(n, 1.25 * expected);
    }
    for (const auto& [p, n] : colourings) {
      EXPECT_GT(n, 0.75 * expected);
      EXPECT_LT(n, 1.25 * expected);
    }
  }
}

TEST(TaskDraw, SequenceAndColoursAreIndependent) {
  // Both come from one stream, one after the other: every pair of a
  // sequence and a colouring must occur (36 for m = 3), i.e. the hidden
  // colour order is not tied to the TAMs' positions.
  std::set<std::pair<std::vector<int>, std::vector<hal::Colour>>> pairs;
  std::set<std::vector<hal::Colour>> hidden_colour_orders;
  for (std::uint64_t seed = 0; seed < 3000; ++seed) {
    const TaskDraw d = draw_tasks(seed, 3);
    pairs.emplace(d.sequence, d.tam_colours);
    std::vector<hal::Colour> hidden;
    for (const int k : d.sequence) hidden.push_back(d.tam_colours[static_cast<std::size_t>(k)]);
    hidden_colour_orders.insert(hidden);
  }
  EXPECT_EQ(pairs.size(), 36u);
  EXPECT_EQ(hidden_colour_orders.size(), 6u);
}

TEST(TaskDraw, RejectsImpossibleTaskCounts) {
  EXPECT_THROW(draw_tasks(1, 0), std::invalid_argument);
  EXPECT_THROW(draw_tasks(1, -1), std::invalid_argument);
  EXPECT_THROW(draw_tasks(1, kMaxTasks + 1), std::invalid_argument);
  EXPECT_NO_THROW(draw_tasks(1, kMaxTasks));
}

TEST(TaskDraw, RandomPermutationOfNothingAndOne) {
  hal::RandomStream rng(3);
  EXPECT_TRUE(random_permutation(rng, 0).empty());
  EXPECT_EQ(random_permutation(rng, 1), std::vector<int>{0});
}

}  // namespace
}  // namespace tsswarm::experiment
