#pragma once
// The Mark I task-sequencing experiment (thesis §3.3, §3.4): each run draws a
// hidden order of the m TAMs and a colour per TAM; a robot learns right or
// wrong immediately after each task.
//
// A robot's progress (keyed by its ID) is the number of tasks of the hidden
// sequence it has done in order. A task at TAM k is RIGHT iff k is the
// (progress + 1)-th TAM of the sequence; RIGHT advances the progress, WRONG
// leaves it unchanged. When the progress reaches m the robot has completed
// one correct sequence (counted with its time) and starts again from 0.
// The run is finished at the target number of sequences. The booths use no
// count bytes (SequencingExperiment does the rest).
#include "tsswarm/experiment/sequencing_experiment.hpp"

namespace tsswarm::experiment {

class Mark1Experiment final : public SequencingExperiment {
 public:
  // Throws std::invalid_argument for a target below 1 or a negative or
  // non-finite task duration.
  explicit Mark1Experiment(TamPort& port, const SequencingParams& p = {});

 private:
  std::uint8_t task_completed(int tam, std::uint8_t robot_id, int count, double t_s) override;
};

}  // namespace tsswarm::experiment
