// Ground sensor driver (ground_sensor_driver.hpp).
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"

#include <cstdio>

namespace tsswarm::runtime::i2c {

GroundSensorDriver::GroundSensorDriver(I2cBus& bus, const GroundCalibration& cal, std::uint8_t address)
    : bus_(bus), cal_(cal), addr_(address) {}

I2cResult GroundSensorDriver::read_raw(std::array<std::uint16_t, 3>& out) {
  std::array<std::uint16_t, 3> v{};
  I2cResult r = i2c_read_be16(bus_, addr_, 0, v);
  if (r) out = v;
  return r;
}

I2cResult GroundSensorDriver::sample() {
  std::array<std::uint16_t, 3> v{};
  I2cResult r = read_raw(v);
  if (!r) {
    ++errors_;
    degraded_ = true;
    char a[8];
    std::snprintf(a, sizeof a, "0x%02x", static_cast<unsigned>(addr_));
    last_error_ = std::string("ground sensor ") + a + " on " + bus_.name() + ": " + r.message();
    return r;
  }
  raw_ = v;
  value_ = cal_.normalise(v);
  has_value_ = true;
  degraded_ = false;
  return r;
}

}  // namespace tsswarm::runtime::i2c
