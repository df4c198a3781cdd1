// The calibration procedures against the fake bus: scripted measurements,
// printed steps, the written files, and a RAB calibration over the simulated
// air that makes the driver read the calibration distance.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "rab_rig.hpp"
#include "tsswarm/runtime/i2c/calibration.hpp"
#include "tsswarm/runtime/i2c/device_models.hpp"

using namespace rig;

namespace {

TEST(CalibrateRab, KFromTheMeanOfScriptedRawRanges) {
  RabRig r;
  r.start();
  int step = 0;
  std::ostringstream out;
  i2c::RabCalibrationOptions opt;
  const auto res = i2c::calibrate_rab(*r.drv, opt, out, [&] {
    // 3 messages per step, raw 1000, 1010, 1020: 102 messages after 34 steps
    for (int m = 0; m < 3; ++m) r.board.deliver(1, 0, static_cast<std::uint16_t>(1000 + 10 * m));
    r.poll_tick();
    ++step;
  });
  EXPECT_EQ(res.messages, 100);
  EXPECT_EQ(step, 34);
  const double mean = (33 * 3030.0 + 1000) / 100.0;  // the last step contributes its first message only
  EXPECT_NEAR(res.mean_raw, mean, 1e-9);
  EXPECT_NEAR(res.k, 20.0 / std::exp(i2c::kRabRangeA + i2c::kRabRangeB * mean), 1e-12);
  EXPECT_NE(out.str().find("20 cm apart"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("k = "), std::string::npos);
  // The file it would write reads back.
  const auto text = i2c::format_rab_calibration({res.k}, "x");
  EXPECT_NEAR(i2c::parse_rab_calibration(text, "t").k, res.k, 1e-9 * res.k);
}

TEST(CalibrateRab, TooFewMessagesIsAClearError) {
  RabRig r;
  r.start();
  i2c::RabCalibrationOptions opt;
  opt.max_steps = 5;
  std::ostringstream out;
  try {
    (void)i2c::calibrate_rab(*r.drv, opt, out, [&] { r.poll_tick(); });
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("only 0 of 100 messages"), std::string::npos) << e.what();
  }
}

TEST(CalibrateRab, OverTheAirTheCalibratedDriverReadsTheCalibrationDistance) {
  RabRig a, b;
  a.start();
  b.start();
  AirLink air{a, b};
  air.bearing_rad = 0.7;
  air.level = 1500;
  a.drv->send_all(pl(0xCA, 0x11, 0, 0));
  a.drv->act();
  std::ostringstream out;
  i2c::RabCalibrationOptions opt;
  const auto res = i2c::calibrate_rab(*b.drv, opt, out, [&] { air.period(); });
  EXPECT_EQ(res.messages, 100);
  // A driver using the new k at the same geometry reads 20 cm.
  i2c::RabDriverConfig cfg;
  cfg.range_k = res.k;
  RabRig c(cfg);
  c.start();
  AirLink air2{a, c};
  air2.bearing_rad = 0.7;
  air2.level = 1500;
  air2.period();
  c.drv->sense();
  ASSERT_EQ(c.drv->packets().size(), 1u);
  EXPECT_NEAR(c.drv->packets()[0].range_cm, 20.0, 0.01);
}

TEST(CalibrateGround, BlackThenWhiteAveraged) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel m;
  bus.attach(0x60, m);
  i2c::GroundSensorDriver g(bus, i2c::GroundCalibration{});
  std::istringstream in("\n\n");
  std::ostringstream out;
  int reads = 0;
  m.set_raw({100, 110, 120});
  const auto cal = i2c::calibrate_ground(g, {.samples = 4}, in, out, [&] {
    ++reads;
    if (reads < 4) m.set_raw({static_cast<std::uint16_t>(100 + 2 * reads), 110, 120});  // 100, 102, 104, 106
    else m.set_raw({900, 910, 920});
  });
  EXPECT_EQ(reads, 8);
  EXPECT_DOUBLE_EQ(cal.black[0], 103.0);
  EXPECT_DOUBLE_EQ(cal.black[1], 110.0);
  EXPECT_DOUBLE_EQ(cal.white[2], 920.0);
  EXPECT_NE(out.str().find("BLACK"), std::string::npos);
  EXPECT_NE(out.str().find("WHITE"), std::string::npos);
  const auto back = i2c::parse_ground_calibration(i2c::format_ground_calibration(cal, "c"), "t");
  EXPECT_EQ(back.black, cal.black);
  EXPECT_EQ(back.white, cal.white);
}

TEST(CalibrateGround, BusErrorAndUnchangedReadingsAreClearErrors) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel m;
  bus.attach(0x60, m);
  i2c::GroundSensorDriver g(bus, i2c::GroundCalibration{});
  {
    std::istringstream in("\n\n");
    std::ostringstream out;
    bus.inject_fault(0x60, i2c::I2cErrc::nack, 1);
    try {
      (void)i2c::calibrate_ground(g, {}, in, out, [] {});
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("nack"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("0x60"), std::string::npos) << e.what();
    }
  }
  {
    std::istringstream in("\n\n");
    std::ostringstream out;
    m.set_raw({500, 500, 500});
    try {
      (void)i2c::calibrate_ground(g, {}, in, out, [] {});
      FAIL();
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("cell 0 reads the same"), std::string::npos) << e.what();
    }
  }
  {
    std::istringstream in("");
    std::ostringstream out;
    EXPECT_THROW((void)i2c::calibrate_ground(g, {}, in, out, [] {}), std::runtime_error);
  }
}

}  // namespace
