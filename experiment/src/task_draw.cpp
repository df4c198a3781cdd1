#include "tsswarm/experiment/task_draw.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace tsswarm::experiment {

std::vector<int> random_permutation(hal::RandomStream& rng, int n) {
  std::vector<int> p;
  for (int i = 0; i < n; ++i) p.push_back(i);
  for (int i = n - 1; i > 0; --i) {
    const auto j = rng.below(static_cast<std::uint32_t>(i) + 1);
    std::swap(p[static_cast<std::size_t>(i)], p[j]);
  }
  return p;
}

TaskDraw draw_tasks(std::uint64_t seed, int m) {
  if (m < 1 || m > kMaxTasks)
    throw std::invalid_argument("a task-sequencing experiment needs 1 to " + std::to_string(kMaxTasks) +
                                " TAMs (one per task colour), got " + std::to_string(m));
  hal::RandomStream rng(hal::derive_seed(seed, kTaskDrawStream));
  TaskDraw d;
  d.sequence = random_permutation(rng, m);
  for (const int c : random_permutation(rng, m)) d.tam_colours.push_back(kTaskColours[static_cast<std::size_t>(c)]);
  return d;
}

}  // namespace tsswarm::experiment
