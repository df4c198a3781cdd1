// link_hal.cpp: see link_hal.hpp.
#include "tsswarm/lb/link/link_hal.hpp"

#include <cmath>

namespace tsswarm::lb {

namespace {
constexpr double kStepsPerCm = 1000.0 / hal::kMaxWheelSpeedCmS;
}

std::int16_t wheel_cm_s_to_steps_s(double cm_s) {
  const double v = hal::clamp_wheel_speed_cm_s(cm_s);
  long s = std::lround(v * kStepsPerCm);
  if (s > 1000) s = 1000;
  if (s < -1000) s = -1000;
  return static_cast<std::int16_t>(s);
}

double wheel_steps_s_to_cm_s(std::int16_t sps) { return static_cast<double>(sps) / kStepsPerCm; }

LinkProximity::LinkProximity(EpuckLinkClient& link, ProximityCalibration cal)
    : LinkDevice(link), cal_(cal) {
  cal_.validate("proximity calibration");
}

std::array<hal::ProximityReading, hal::kProximityCount> LinkProximity::read() const {
  std::array<hal::ProximityReading, hal::kProximityCount> r{};
  const bool ok = !link_.degraded() && link_.prox_known();
  for (int i = 0; i < hal::kProximityCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    r[k].angle_rad = hal::kProximityAngleRad[k];
    r[k].value = ok ? cal_.normalise(i, link_.reflected()[k]) : 0.0;
  }
  return r;
}

void LinkWheels::set_speed_cm_s(double left_cm_s, double right_cm_s) {
  cm_s_ = {hal::clamp_wheel_speed_cm_s(left_cm_s), hal::clamp_wheel_speed_cm_s(right_cm_s)};
  epoch_ = link_.command_epoch();
  if (link_.degraded()) {
    cm_s_ = {0.0, 0.0};  // nothing is sent; the firmware's watchdog holds the wheels
    return;
  }
  link_.command().left_sps = wheel_cm_s_to_steps_s(cm_s_.left_cm_s);
  link_.command().right_sps = wheel_cm_s_to_steps_s(cm_s_.right_cm_s);
}

hal::Wheels::Speeds LinkWheels::commanded_cm_s() const {
  if (link_.degraded() || epoch_ != link_.command_epoch()) return {0.0, 0.0};
  return cm_s_;
}

void LinkRingLeds::set_mask(std::uint8_t mask) {
  if (link_.degraded()) return;
  link_.command().ring_leds = mask;
}

std::uint8_t LinkRingLeds::mask() const { return link_.degraded() ? 0 : link_.command().ring_leds; }

}  // namespace tsswarm::lb
