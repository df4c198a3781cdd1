#include "tsswarm/runtime/robot/controller_factory.hpp"

#include <stdexcept>

#include "tsswarm/controller/mark1_controller.hpp"
#include "tsswarm/controller/random_walk.hpp"

namespace tsswarm::runtime::robot {

std::unique_ptr<hal::Controller> make_controller(const RobotConfig& cfg, const hal::RobotDevices& dev) {
  if (cfg.controller_type == "random_walk") return std::make_unique<controller::RandomWalk>(dev, cfg.walk);
  if (cfg.controller_type == "mark1" || cfg.controller_type == "mark2") {
    // Mark II is the same controller, variant mark2 (docs/controller-mark2.md).
    controller::Mark1Params p = cfg.mark1;
    p.tasks = cfg.tasks;
    p.variant = cfg.controller_type == "mark2" ? controller::Variant::mark2 : controller::Variant::mark1;
    try {
      return std::make_unique<controller::Mark1Controller>(dev, p);
    } catch (const std::invalid_argument& e) {
      throw ConfigError(cfg.file.empty() ? "(defaults)" : cfg.file, cfg.controller_type, e.what());
    }
  }
  throw ConfigError(cfg.file.empty() ? "(defaults)" : cfg.file, "controller.type",
                    "unknown controller \"" + cfg.controller_type + "\"");
}

}  // namespace tsswarm::runtime::robot
