#include "tsswarm/controller/mark1_controller.hpp"

namespace tsswarm::controller {

// Placeholder while the state machine is written: stands still, LEDs off.
Mark1Controller::Mark1Controller(const hal::RobotDevices& dev, const Mark1Params& p) : dev_(dev), p_(p) {}

void Mark1Controller::step() {
  dev_.wheels.set_speed_cm_s(0, 0);
  dev_.rgb_leds.set_all(hal::Colour::off);
}

}  // namespace tsswarm::controller
