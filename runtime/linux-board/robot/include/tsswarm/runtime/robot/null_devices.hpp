#pragma once
// Inert hal devices for what the configuration switches off ([camera]
// enabled = false, ...): no readings, commands accepted (clamped where the
// hal says so) and dropped.
#include <array>
#include <cstdint>
#include <span>

#include "tsswarm/hal/ground_sensor.hpp"
#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/hal/proximity_sensors.hpp"
#include "tsswarm/hal/rab.hpp"
#include "tsswarm/hal/rgb_leds.hpp"
#include "tsswarm/hal/ring_leds.hpp"
#include "tsswarm/hal/tam_link.hpp"
#include "tsswarm/hal/wheels.hpp"

namespace tsswarm::runtime::robot {

class NullWheels final : public hal::Wheels {
 public:
  void set_speed_cm_s(double l, double r) override { s_ = {hal::clamp_wheel_speed_cm_s(l), hal::clamp_wheel_speed_cm_s(r)}; }
  Speeds commanded_cm_s() const override { return s_; }

 private:
  Speeds s_{0.0, 0.0};
};

class NullProximity final : public hal::ProximitySensors {
 public:
  std::array<hal::ProximityReading, hal::kProximityCount> read() const override {
    std::array<hal::ProximityReading, hal::kProximityCount> r{};
    for (std::size_t i = 0; i < r.size(); ++i) r[i] = {0.0, hal::kProximityAngleRad[i]};
    return r;
  }
};

class NullRingLeds final : public hal::RingLeds {
 public:
  void set_mask(std::uint8_t m) override { m_ = m; }
  std::uint8_t mask() const override { return m_; }

 private:
  std::uint8_t m_ = 0;
};

class NullTamLink final : public hal::TamLink {
 public:
  void send_byte(std::uint8_t) override {}
  std::span<const std::uint8_t> received() const override { return {}; }
};

class NullRab final : public hal::RabActuator, public hal::RabSensor {
 public:
  void send_all(const hal::RabPayload&) override {}
  void send_on(int, const hal::RabPayload&) override {}
  void silence() override {}
  std::span<const hal::RabPacket> packets() const override { return {}; }
};

class NullRgbLeds final : public hal::RgbLeds {
 public:
  void set_all(hal::Colour c) override { c_ = c; }
  hal::Colour current() const override { return c_; }

 private:
  hal::Colour c_ = hal::Colour::off;
};

class NullGround final : public hal::GroundSensor {
 public:
  std::array<double, 3> read() const override { return {1.0, 1.0, 1.0}; }  // white floor
};

class NullCamera final : public hal::OmniCamera {
 public:
  std::span<const hal::Blob> blobs() const override { return {}; }
};

}  // namespace tsswarm::runtime::robot
