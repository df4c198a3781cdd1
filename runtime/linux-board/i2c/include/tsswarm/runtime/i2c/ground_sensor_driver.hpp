#pragma once
// Ground sensor board driver (I2C 0x60: registers 0..5, three big-endian
// 16-bit values left, centre, right) -> hal::GroundSensor.
// sample() does the bus read (call it in the loop's sense phase); read()
// only returns the last good values (no bus I/O on the controller's call).
#include <array>
#include <cstdint>
#include <string>

#include "tsswarm/hal/ground_sensor.hpp"
#include "tsswarm/runtime/i2c/calibration_file.hpp"
#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

class GroundSensorDriver final : public hal::GroundSensor {
 public:
  GroundSensorDriver(I2cBus& bus, const GroundCalibration& cal, std::uint8_t address = 0x60);

  // One bus transaction. On success the calibrated values replace the
  // previous ones and degraded() clears; on failure the previous values are
  // kept, degraded() is true and last_error() tells why.
  I2cResult sample();
  std::array<double, 3> read() const override { return value_; }  // 0 = black, 1 = white, clamped
  std::array<std::uint16_t, 3> raw() const { return raw_; }        // last good raw values
  bool has_value() const { return has_value_; }                   // a sample has succeeded

  bool degraded() const { return degraded_; }
  const std::string& last_error() const { return last_error_; }
  std::uint64_t errors() const { return errors_; }

  // Raw read without calibration (the calibration tool).
  I2cResult read_raw(std::array<std::uint16_t, 3>& out);

 private:
  I2cBus& bus_;
  GroundCalibration cal_;
  std::uint8_t addr_;
  std::array<double, 3> value_{1.0, 1.0, 1.0};
  std::array<std::uint16_t, 3> raw_{};
  bool has_value_ = false;
  bool degraded_ = false;
  std::string last_error_;
  std::uint64_t errors_ = 0;
};

}  // namespace tsswarm::runtime::i2c
