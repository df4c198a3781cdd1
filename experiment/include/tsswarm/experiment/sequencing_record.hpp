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
  // RIGHT / WRONG replies. Mark I: one per task. Mark II: one per whole
  // attempt of m tasks (its m-th task), so tasks_right = sequences().
  int tasks_right = 0;
  int tasks_wrong = 0;
  int tasks_abandoned = 0;  // robots that left a TAM before the task was done
  // Mark II only (0 in Mark I):
  int tasks_done = 0;            // DONE replies (tasks 1..m-1 of an attempt)
  int count_disagreements = 0;   // tasks whose count byte (c > 0) differed from the ledger's progress
  int bad_count_bytes = 0;       // count bytes ignored because their count was >= m

  int sequences() const { return static_cast<int>(sequence_times_s.size()); }
};

}  // namespace tsswarm::experiment
