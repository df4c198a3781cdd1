// Ground sensor and RGB LED drivers against their register models, with faults.
#include <gtest/gtest.h>

#include "tsswarm/runtime/i2c/device_models.hpp"
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"
#include "tsswarm/runtime/i2c/rgb_led_driver.hpp"

namespace i2c = tsswarm::runtime::i2c;
namespace hal = tsswarm::hal;
using i2c::I2cErrc;

namespace {

i2c::GroundCalibration cal() {
  i2c::GroundCalibration c;
  c.black = {100, 200, 300};
  c.white = {1100, 1200, 1300};
  return c;
}

TEST(GroundSensorDriver, CalibratedValuesLeftCentreRight) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel m;
  bus.attach(0x60, m);
  i2c::GroundSensorDriver g(bus, cal());
  EXPECT_FALSE(g.has_value());
  m.set_raw({600, 200, 5000});
  ASSERT_TRUE(g.sample().ok());
  EXPECT_TRUE(g.has_value());
  const auto v = g.read();
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 0.0);
  EXPECT_DOUBLE_EQ(v[2], 1.0);
  EXPECT_EQ(g.raw(), (std::array<std::uint16_t, 3>{600, 200, 5000}));
  EXPECT_EQ(bus.transfers(), 1u) << "one combined transaction per sample";
  const hal::GroundSensor& h = g;
  EXPECT_EQ(h.read(), v);
  EXPECT_EQ(bus.transfers(), 1u) << "read() never touches the bus";
}

TEST(GroundSensorDriver, FaultKeepsLastGoodValueFlagsAndRecovers) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel m;
  bus.attach(0x60, m);
  i2c::GroundSensorDriver g(bus, cal());
  m.set_raw({1100, 1200, 1300});
  ASSERT_TRUE(g.sample().ok());
  for (I2cErrc code : {I2cErrc::nack, I2cErrc::timeout, I2cErrc::bus_error}) {
    m.set_raw({100, 200, 300});
    bus.inject_fault(0x60, code, 1);
    EXPECT_EQ(g.sample().code, code);
    EXPECT_TRUE(g.degraded());
    EXPECT_NE(g.last_error().find("ground sensor 0x60 on fake"), std::string::npos) << g.last_error();
    EXPECT_NE(g.last_error().find(std::string(i2c::i2c_errc_name(code))), std::string::npos) << g.last_error();
    EXPECT_EQ(g.read(), (std::array<double, 3>{1, 1, 1})) << "no half-read or garbage values";
    ASSERT_TRUE(g.sample().ok());
    EXPECT_FALSE(g.degraded());
    EXPECT_EQ(g.read(), (std::array<double, 3>{0, 0, 0}));
    m.set_raw({1100, 1200, 1300});
    ASSERT_TRUE(g.sample().ok());
  }
  EXPECT_EQ(g.errors(), 3u);
}

TEST(RgbLedDriver, WritesTheColourOnceAndOnlyOnChange) {
  i2c::FakeI2cBus bus;
  i2c::RgbLedModel m;
  bus.attach(0x61, m);
  i2c::RgbLedDriver leds(bus);
  leds.set_all(hal::Colour::cyan);
  EXPECT_EQ(leds.current(), hal::Colour::cyan);
  EXPECT_EQ(m.writes(), 0u) << "set_all does no bus I/O";
  ASSERT_TRUE(leds.apply().ok());
  for (const auto& led : m.leds()) EXPECT_EQ(led, (std::array<std::uint8_t, 3>{0, 255, 255}));
  ASSERT_TRUE(leds.apply().ok());
  EXPECT_EQ(m.writes(), 1u) << "unchanged colour: no write";
  leds.set_all(hal::Colour::orange);
  ASSERT_TRUE(leds.apply().ok());
  for (const auto& led : m.leds()) EXPECT_EQ(led, (std::array<std::uint8_t, 3>{255, 128, 0}));
  ASSERT_TRUE(leds.off().ok());
  for (const auto& led : m.leds()) EXPECT_EQ(led, (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(m.writes(), 3u);
  EXPECT_EQ(m.refused(), 0u);
}

TEST(RgbLedDriver, FailedWriteIsRetriedUntilTheLedsAnswer) {
  i2c::FakeI2cBus bus;
  i2c::RgbLedModel m;
  bus.attach(0x61, m);
  i2c::RgbLedDriver leds(bus);
  leds.set_all(hal::Colour::magenta);
  bus.inject_fault(0x61, I2cErrc::timeout, 2);
  EXPECT_EQ(leds.apply().code, I2cErrc::timeout);
  EXPECT_TRUE(leds.degraded());
  EXPECT_NE(leds.last_error().find("RGB LEDs 0x61"), std::string::npos) << leds.last_error();
  EXPECT_FALSE(leds.shown_known());
  EXPECT_EQ(leds.apply().code, I2cErrc::timeout);
  EXPECT_EQ(m.writes(), 0u);
  ASSERT_TRUE(leds.apply().ok());
  EXPECT_FALSE(leds.degraded());
  EXPECT_EQ(leds.shown(), hal::Colour::magenta);
  for (const auto& led : m.leds()) EXPECT_EQ(led, (std::array<std::uint8_t, 3>{255, 0, 255}));
}

}  // namespace
