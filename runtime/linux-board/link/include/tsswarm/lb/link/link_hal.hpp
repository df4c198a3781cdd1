#pragma once
// hal/ implementations on top of the dsPIC link client: the e-puck base's
// proximity sensors, wheels, ring LEDs and the ircom link to a TAM. Units
// and conventions are exactly the hal's (and sim-hal's):
//   - proximity: 8 readings in sensor order 0..7 (front-right, then
//     clockwise, = the SENSOR frame's order), value in [0, 1] through the
//     ProximityCalibration, angle = hal::kProximityAngleRad[i];
//   - wheels: cm/s, clamped by hal::clamp_wheel_speed_cm_s, sent as steps/s
//     = round(v * 1000 / kMaxWheelSpeedCmS) (so +-12.9 cm/s = +-1000 steps/s,
//     the firmware's clamp);
//   - ring LEDs: bit i = LED i, front then clockwise (= the ACTUATOR byte);
//   - TamLink: bytes queued for the next ACTUATOR frames (8 per frame at
//     most, the rest waits), bytes received = this step's SENSOR frame(s).
// Every adapter reports degraded() / last_error() from the client. While the
// link is degraded: wheels are commanded 0 (and nothing is sent), LEDs off,
// proximity reads 0, nothing is received, bytes to send are dropped; cached
// commands from before the fault are forgotten (command_epoch).
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "tsswarm/hal/proximity_sensors.hpp"
#include "tsswarm/hal/ring_leds.hpp"
#include "tsswarm/hal/tam_link.hpp"
#include "tsswarm/hal/wheels.hpp"
#include "tsswarm/lb/link/epuck_link_client.hpp"
#include "tsswarm/lb/link/proximity_calibration.hpp"

namespace tsswarm::lb {

// hal cm/s (already clamped or not) -> firmware steps/s, in [-1000, 1000].
std::int16_t wheel_cm_s_to_steps_s(double cm_s);
double wheel_steps_s_to_cm_s(std::int16_t sps);

class LinkDevice {
 public:
  explicit LinkDevice(EpuckLinkClient& link) : link_(link) {}
  bool degraded() const { return link_.degraded(); }
  const std::string& last_error() const { return link_.last_error(); }

 protected:
  EpuckLinkClient& link_;
};

class LinkProximity final : public hal::ProximitySensors, public LinkDevice {
 public:
  LinkProximity(EpuckLinkClient& link, ProximityCalibration cal);
  std::array<hal::ProximityReading, hal::kProximityCount> read() const override;
  const ProximityCalibration& calibration() const { return cal_; }

 private:
  ProximityCalibration cal_;
};

class LinkWheels final : public hal::Wheels, public LinkDevice {
 public:
  explicit LinkWheels(EpuckLinkClient& link) : LinkDevice(link) {}
  void set_speed_cm_s(double left_cm_s, double right_cm_s) override;
  Speeds commanded_cm_s() const override;

 private:
  Speeds cm_s_{0.0, 0.0};
  std::uint64_t epoch_ = 0;
};

class LinkRingLeds final : public hal::RingLeds, public LinkDevice {
 public:
  explicit LinkRingLeds(EpuckLinkClient& link) : LinkDevice(link) {}
  void set_mask(std::uint8_t mask) override;
  std::uint8_t mask() const override;
};

class LinkTamLink final : public hal::TamLink, public LinkDevice {
 public:
  explicit LinkTamLink(EpuckLinkClient& link) : LinkDevice(link) {}
  void send_byte(std::uint8_t b) override { link_.queue_ircom(b); }
  std::span<const std::uint8_t> received() const override { return link_.ircom_received(); }
};

}  // namespace tsswarm::lb
