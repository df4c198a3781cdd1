#include "tsswarm/experiment/mark2_experiment.hpp"

#include <stdexcept>
#include <string>

#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {

Mark2Experiment::Mark2Experiment(TamPort& port, const SequencingParams& p) : SequencingExperiment(port, p, true) {}

std::uint8_t Mark2Experiment::task_completed(int tam, std::uint8_t robot_id, int count, double t_s) {
  const int m = tasks();
  // The booths accept counts 0..m-1 only.
  if (count < 0 || count >= m)
    throw std::logic_error("Mark II booth reported count " + std::to_string(count) + " for m = " + std::to_string(m));
  RobotLedger& ledger = ledger_mut();
  SequencingRecord& record = record_mut();
  if (count == 0) {
    ledger.restart(robot_id, false);
  } else if (count != ledger.progress(robot_id)) {
    ledger.resize(robot_id, count);
    ++record.count_disagreements;
  }
  ledger.append(robot_id, tam);
  if (ledger.progress(robot_id) < m) {
    ++record.tasks_done;
    return TAM_ROBOT_DONE;
  }
  const bool right = ledger.attempt(robot_id) == record.hidden_tams;
  ledger.restart(robot_id, right);
  if (!right) {
    ++record.tasks_wrong;
    return TAM_ROBOT_WRONG;
  }
  ++record.tasks_right;
  record.sequence_times_s.push_back(t_s);
  return TAM_ROBOT_RIGHT;
}

}  // namespace tsswarm::experiment
