#pragma once
// The settings of a task-sequencing experiment (Mark I and Mark II).

namespace tsswarm::experiment {

struct SequencingParams {
  // How long a robot must stay in a TAM after its ID was received for the
  // task to count, s. Not given by the thesis; 2 s is long enough for the
  // ircom link (a byte every 200 ms) and short next to the minutes a
  // sequence takes (docs/protocols/tam-robot.md).
  double task_duration_s = 2.0;
  // The run is finished after this many correct sequences (thesis: 10).
  int target_sequences = 10;
};

}  // namespace tsswarm::experiment
