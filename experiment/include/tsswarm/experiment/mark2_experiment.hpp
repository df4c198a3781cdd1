#pragma once
// The Mark II task-sequencing experiment (thesis §4.1): the run's secrets are
// drawn as in Mark I (same seed, same hidden sequence and colours), but a
// robot learns right or wrong only after a whole attempt of m tasks.
//
// The booths wait for each robot's count byte (protocol/tam_robot.h): the
// number c of tasks the robot says it has already done in its current
// attempt. The ledger keeps every robot's attempt (the TAMs it performed, in
// order, keyed by its ID). On a completed task at TAM k with count c:
//   - c = 0: the robot starts a new attempt (the previous one, if any, is
//     dropped without a verdict: the guardians switched candidate);
//   - else if c differs from the ledger's progress (robot and TAMs disagree,
//     e.g. a robot pushed out of a booth after its verdict was decided), the
//     attempt is cut to its first c TAMs or padded to c with
//     RobotLedger::kUnknownTam, which matches no TAM, and the disagreement is
//     counted (SequencingRecord::count_disagreements);
//   then k is appended. If the attempt now holds m tasks, the reply is RIGHT
//   iff it is the hidden sequence (a correct sequence, counted with its
//   time), WRONG otherwise, and the attempt restarts; else the reply is DONE.
// tasks_right / tasks_wrong count these whole-attempt verdicts, tasks_done
// the DONE replies. The run is finished at the target number of sequences.
#include "tsswarm/experiment/sequencing_experiment.hpp"

namespace tsswarm::experiment {

class Mark2Experiment final : public SequencingExperiment {
 public:
  // Throws std::invalid_argument for a target below 1 or a negative or
  // non-finite task duration.
  explicit Mark2Experiment(TamPort& port, const SequencingParams& p = {});

 private:
  std::uint8_t task_completed(int tam, std::uint8_t robot_id, int count, double t_s) override;
};

}  // namespace tsswarm::experiment
