// Two robots' drivers talking over a simulated air through the real firmware
// on both ends (encoder, decoder, bearing and range computation).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rab_rig.hpp"

using namespace rig;

namespace {

TEST(RabAir, PayloadAndBearingArriveThroughBothFirmwares) {
  for (double deg : {0.0, 45.0, 100.0, -60.0, -150.0, 180.0}) {
    RabRig a, b;
    a.start();
    b.start();
    AirLink air{a, b};
    air.bearing_rad = deg * std::numbers::pi / 180.0;
    a.drv->send_all(pl(0x5A, 0x01, 0x80, 0xFF));
    a.drv->act();
    std::vector<tsswarm::hal::RabPacket> got;
    for (int t = 0; t < 5; ++t) {
      air.period();
      b.drv->sense();
      got.insert(got.end(), b.drv->packets().begin(), b.drv->packets().end());
    }
    ASSERT_EQ(got.size(), 5u) << deg << " deg: one message per 20 ms period";
    for (const auto& p : got) {
      EXPECT_EQ(p.data, (tsswarm::hal::RabPayload{0x5A, 0x01, 0x80, 0xFF}));
      double d = std::remainder(p.bearing_rad - air.bearing_rad, 2 * std::numbers::pi);
      EXPECT_LT(std::abs(d), 0.15) << deg << " deg: got " << p.bearing_rad;
      EXPECT_GT(p.range_cm, 0.0);
    }
    EXPECT_FALSE(b.drv->degraded());
  }
}

TEST(RabAir, StrongerSignalReadsCloser) {
  RabRig a, b;
  a.start();
  b.start();
  AirLink air{a, b};
  a.drv->send_all(pl(1, 2, 3, 4));
  a.drv->act();
  air.level = 3000;
  air.period();
  b.drv->sense();
  ASSERT_EQ(b.drv->packets().size(), 1u);
  const double near = b.drv->packets()[0].range_cm;
  air.level = 800;
  air.period();
  b.drv->sense();
  ASSERT_EQ(b.drv->packets().size(), 1u);
  EXPECT_GT(b.drv->packets()[0].range_cm, near);
}

}  // namespace
