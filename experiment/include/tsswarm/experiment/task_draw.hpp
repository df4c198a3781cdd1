#pragma once
// The secrets of a task-sequencing run, drawn from its seed: the hidden
// correct order of the m TAMs and which task colour each TAM shows (thesis
// §3.4: both are random per run).
#include <array>
#include <cstdint>
#include <vector>

#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/random_stream.hpp"

namespace tsswarm::experiment {

// The task colours, in the order the first m are used (R, G, B as in the
// thesis, O for the fourth, then white). The robots' role colours (cyan,
// yellow, magenta) are never task colours.
inline constexpr std::array<hal::Colour, 5> kTaskColours = {hal::Colour::red, hal::Colour::green, hal::Colour::blue,
                                                           hal::Colour::orange, hal::Colour::white};
inline constexpr int kMaxTasks = static_cast<int>(kTaskColours.size());

// The sub-stream of the experiment seed the draw uses (hal::derive_seed).
// The simulator uses index 0 and 2^32 + i, 2^33 + i (i < 2^32) for its own
// streams; 3 * 2^32 is free in both worlds.
inline constexpr std::uint64_t kTaskDrawStream = 3ull << 32;

struct TaskDraw {
  std::vector<int> sequence;            // TAM indices in the correct order (a permutation of 0..m-1)
  std::vector<hal::Colour> tam_colours;  // colour of TAM k (a permutation of the first m task colours)
};

// A uniformly random permutation of 0..n-1 (Fisher-Yates).
std::vector<int> random_permutation(hal::RandomStream& rng, int n);

// Draws the sequence, then the colours, from derive_seed(seed,
// kTaskDrawStream). Throws std::invalid_argument unless 1 <= m <= kMaxTasks.
TaskDraw draw_tasks(std::uint64_t seed, int m);

}  // namespace tsswarm::experiment
