#pragma once
// TS-Swarm Mark I_m (thesis §3.3): the probabilistic finite state machine with
// the roles runner, guardian, link and tail. Written only against hal/; the
// same code runs in the simulator and on the robot.
#include "tsswarm/controller/mark1_params.hpp"
#include "tsswarm/hal/robot_devices.hpp"

namespace tsswarm::controller {

enum class Role : std::uint8_t { runner, guardian, link, tail };

class Mark1Controller final : public hal::Controller {
 public:
  Mark1Controller(const hal::RobotDevices& dev, const Mark1Params& p = {});
  void step() override;

  Role role() const { return role_; }

 private:
  hal::RobotDevices dev_;
  Mark1Params p_;
  Role role_ = Role::runner;
};

}  // namespace tsswarm::controller
