#pragma once
// RGB LED driver (I2C 0x61: one 9-byte write, no register byte: LED2 R G B,
// LED1 R G B, LED0 R G B) -> hal::RgbLeds. set_all() records the colour
// (controller thread, no bus I/O); apply() writes it (the loop's act phase)
// when it changed or the previous write failed.
#include <cstdint>
#include <string>

#include "tsswarm/hal/rgb_leds.hpp"
#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

class RgbLedDriver final : public hal::RgbLeds {
 public:
  explicit RgbLedDriver(I2cBus& bus, std::uint8_t address = 0x61);

  void set_all(hal::Colour c) override { wanted_ = c; }
  hal::Colour current() const override { return wanted_; }

  // Writes the wanted colour if it differs from what the LEDs are known to
  // show (always after a failure or before the first success). One transaction.
  I2cResult apply();
  // set_all(off) + apply() (shutdown).
  I2cResult off();
  bool shown_known() const { return shown_known_; }
  hal::Colour shown() const { return shown_; }  // last colour written successfully

  bool degraded() const { return degraded_; }
  const std::string& last_error() const { return last_error_; }
  std::uint64_t errors() const { return errors_; }

 private:
  I2cBus& bus_;
  std::uint8_t addr_;
  hal::Colour wanted_ = hal::Colour::off;
  hal::Colour shown_ = hal::Colour::off;
  bool shown_known_ = false;
  bool degraded_ = false;
  std::string last_error_;
  std::uint64_t errors_ = 0;
};

}  // namespace tsswarm::runtime::i2c
