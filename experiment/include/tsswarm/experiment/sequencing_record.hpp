#pragma once
// What a task-sequencing run records (thesis §3.4: times to 1, 5 and 10
// correct sequences; tasks performed right and wrong).
#include <vector>

#include "tsswarm/hal/colour.hpp"

namespace tsswarm::experiment {

struct SequencingRecord {
  std::vector<int> hidden_tams;               // the hidden sequence as TAM indices
  std::vector<hal::Colour> hidden_colours;    // the same as the TAMs' colours
  std::vector<hal::Colour> tam_colours;       // colour of TAM k
  std::vector<double> sequence_times_s;       // completion time of each correct sequence, in order
  int tasks_right = 0;
  int tasks_wrong = 0;
  int tasks_abandoned = 0;  // robots that left a TAM before the task was done

  int sequences() const { return static_cast<int>(sequence_times_s.size()); }
};

}  // namespace tsswarm::experiment
