#pragma once
// What the controller is handed instead of the raw drivers: thin hal wrappers
// that make a degraded device safe (docs/runtime/robot.md, "Device health").
//  - GuardedWheels: while the dsPIC link is degraded every command becomes
//    0, 0 (and the loop stops the wheels the moment the link degrades), so a
//    command computed from stale proximity is never applied when the link
//    comes back. The firmware's own watchdog stops the motors meanwhile.
//  - GuardedProximity: while the link is degraded all readings are 0
//    (nothing seen; the wheels are held anyway).
//  - GuardedRab / GuardedCamera: no packets / no blobs while degraded,
//    never a stale step's.
// Healthy devices pass through unchanged, so the wrappers do not alter units
// or conventions (the HAL conformance suite runs on the unwrapped drivers).
#include <span>

#include "tsswarm/hal/device_health.hpp"
#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/hal/proximity_sensors.hpp"
#include "tsswarm/hal/rab.hpp"
#include "tsswarm/hal/wheels.hpp"

namespace tsswarm::runtime::robot {

class GuardedWheels final : public hal::Wheels {
 public:
  GuardedWheels(hal::Wheels& inner, const hal::DeviceHealth& health) : inner_(inner), health_(health) {}
  void set_speed_cm_s(double left_cm_s, double right_cm_s) override {
    if (health_.degraded(hal::Device::dspic_link)) {
      ++suppressed_;
      inner_.set_speed_cm_s(0.0, 0.0);
      return;
    }
    inner_.set_speed_cm_s(left_cm_s, right_cm_s);
  }
  Speeds commanded_cm_s() const override { return inner_.commanded_cm_s(); }
  // Commands replaced by a stop while the link was degraded.
  unsigned long suppressed() const { return suppressed_; }

 private:
  hal::Wheels& inner_;
  const hal::DeviceHealth& health_;
  unsigned long suppressed_ = 0;
};

class GuardedProximity final : public hal::ProximitySensors {
 public:
  GuardedProximity(const hal::ProximitySensors& inner, const hal::DeviceHealth& health)
      : inner_(inner), health_(health) {}
  std::array<hal::ProximityReading, hal::kProximityCount> read() const override {
    if (!health_.degraded(hal::Device::dspic_link)) return inner_.read();
    std::array<hal::ProximityReading, hal::kProximityCount> r{};
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = {0.0, hal::kProximityAngleRad[i]};
    return r;
  }

 private:
  const hal::ProximitySensors& inner_;
  const hal::DeviceHealth& health_;
};

class GuardedRabSensor final : public hal::RabSensor {
 public:
  GuardedRabSensor(const hal::RabSensor& inner, const hal::DeviceHealth& health) : inner_(inner), health_(health) {}
  std::span<const hal::RabPacket> packets() const override {
    if (health_.degraded(hal::Device::rab)) return {};
    return inner_.packets();
  }

 private:
  const hal::RabSensor& inner_;
  const hal::DeviceHealth& health_;
};

class GuardedCamera final : public hal::OmniCamera {
 public:
  GuardedCamera(const hal::OmniCamera& inner, const hal::DeviceHealth& health) : inner_(inner), health_(health) {}
  std::span<const hal::Blob> blobs() const override {
    if (health_.degraded(hal::Device::camera)) return {};
    return inner_.blobs();
  }

 private:
  const hal::OmniCamera& inner_;
  const hal::DeviceHealth& health_;
};

}  // namespace tsswarm::runtime::robot
