// RGB LED driver (rgb_led_driver.hpp).
#include "tsswarm/runtime/i2c/rgb_led_driver.hpp"

#include <array>
#include <cstdio>

namespace tsswarm::runtime::i2c {

RgbLedDriver::RgbLedDriver(I2cBus& bus, std::uint8_t address) : bus_(bus), addr_(address) {}

I2cResult RgbLedDriver::apply() {
  if (shown_known_ && shown_ == wanted_) return {};
  const hal::Rgb8 c = hal::colour_rgb(wanted_);
  const std::array<std::uint8_t, 9> b{c.r, c.g, c.b, c.r, c.g, c.b, c.r, c.g, c.b};  // LED2, LED1, LED0
  I2cResult r = i2c_write(bus_, addr_, b);
  if (!r) {
    ++errors_;
    degraded_ = true;
    shown_known_ = false;  // a failed write may have landed partly: write again next time
    char a[8];
    std::snprintf(a, sizeof a, "0x%02x", static_cast<unsigned>(addr_));
    last_error_ = std::string("RGB LEDs ") + a + " on " + bus_.name() + ": " + r.message();
    return r;
  }
  shown_ = wanted_;
  shown_known_ = true;
  degraded_ = false;
  return r;
}

I2cResult RgbLedDriver::off() {
  set_all(hal::Colour::off);
  return apply();
}

}  // namespace tsswarm::runtime::i2c
