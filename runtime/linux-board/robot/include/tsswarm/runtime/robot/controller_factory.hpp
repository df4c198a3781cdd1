#pragma once
// Builds the configured controller ([controller] type) on a robot's devices:
// the same classes, with the same parameters, as the simulator's tsswarm tool.
#include <memory>

#include "tsswarm/hal/robot_devices.hpp"
#include "tsswarm/runtime/robot/config.hpp"

namespace tsswarm::runtime::robot {

// Throws ConfigError (key controller.type / controller.tasks) if the
// controller rejects its parameters.
std::unique_ptr<hal::Controller> make_controller(const RobotConfig& cfg, const hal::RobotDevices& dev);

}  // namespace tsswarm::runtime::robot
