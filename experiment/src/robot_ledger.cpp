#include "tsswarm/experiment/robot_ledger.hpp"

namespace tsswarm::experiment {

void RobotLedger::restart(std::uint8_t robot_id, bool completed) {
  Robot& r = robots_[robot_id];
  r.attempt.clear();
  if (completed) ++r.sequences;
}

void RobotLedger::clear() {
  for (Robot& r : robots_) r = Robot{};
}

}  // namespace tsswarm::experiment
