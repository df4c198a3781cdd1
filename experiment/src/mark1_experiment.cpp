#include "tsswarm/experiment/mark1_experiment.hpp"

#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {

Mark1Experiment::Mark1Experiment(TamPort& port, const SequencingParams& p) : SequencingExperiment(port, p, false) {}

std::uint8_t Mark1Experiment::task_completed(int tam, std::uint8_t robot_id, int, double t_s) {
  RobotLedger& ledger = ledger_mut();
  SequencingRecord& record = record_mut();
  const int m = tasks();
  const int progress = ledger.progress(robot_id);
  if (record.hidden_tams[static_cast<std::size_t>(progress)] != tam) {
    ++record.tasks_wrong;
    return TAM_ROBOT_WRONG;
  }
  ++record.tasks_right;
  ledger.append(robot_id, tam);
  if (progress + 1 == m) {
    ledger.restart(robot_id, true);
    record.sequence_times_s.push_back(t_s);
  }
  return TAM_ROBOT_RIGHT;
}

}  // namespace tsswarm::experiment
