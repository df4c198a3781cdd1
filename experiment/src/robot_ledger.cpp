#include "tsswarm/experiment/robot_ledger.hpp"

#include <stdexcept>
#include <string>

namespace tsswarm::experiment {

void RobotLedger::restart(std::uint8_t robot_id, bool completed) {
  Robot& r = robots_[robot_id];
  r.attempt.clear();
  if (completed) ++r.sequences;
}

void RobotLedger::resize(std::uint8_t robot_id, int length) {
  if (length < 0) throw std::invalid_argument("an attempt cannot be " + std::to_string(length) + " tasks long");
  robots_[robot_id].attempt.resize(static_cast<std::size_t>(length), kUnknownTam);
}

void RobotLedger::clear() {
  for (Robot& r : robots_) r = Robot{};
}

}  // namespace tsswarm::experiment
