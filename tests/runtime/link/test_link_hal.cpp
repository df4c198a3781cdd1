// The hal adapters on the link client: units and conventions identical to
// hal/ and sim-hal, and their behaviour while the link is degraded.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "link_test_util.hpp"
#include "tsswarm/lb/link/link_hal.hpp"

namespace tsswarm::lb::test {
namespace {

TEST(LbLinkHalUnits, WheelSpeedsCmPerSecondToSteps) {
  EXPECT_EQ(wheel_cm_s_to_steps_s(0.0), 0);
  EXPECT_EQ(wheel_cm_s_to_steps_s(hal::kMaxWheelSpeedCmS), 1000);
  EXPECT_EQ(wheel_cm_s_to_steps_s(-hal::kMaxWheelSpeedCmS), -1000);
  EXPECT_EQ(wheel_cm_s_to_steps_s(50.0), 1000);  // the hal's clamp
  EXPECT_EQ(wheel_cm_s_to_steps_s(-50.0), -1000);
  EXPECT_EQ(wheel_cm_s_to_steps_s(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(wheel_cm_s_to_steps_s(6.45), 500);
  EXPECT_EQ(wheel_cm_s_to_steps_s(1.0), 78);  // 77.52 steps per cm
  EXPECT_NEAR(wheel_steps_s_to_cm_s(1000), 12.9, 1e-12);
  for (double v = -13.0; v <= 13.0; v += 0.37)
    EXPECT_LE(std::abs(wheel_steps_s_to_cm_s(wheel_cm_s_to_steps_s(v)) - hal::clamp_wheel_speed_cm_s(v)), 0.0065);
}

TEST(LbLinkHalUnits, ProximityNormalisation) {
  ProximityCalibration c;
  c.no_obstacle.fill(100);
  c.contact.fill(1100);
  EXPECT_DOUBLE_EQ(c.normalise(0, 100), 0.0);
  EXPECT_DOUBLE_EQ(c.normalise(0, 600), 0.5);
  EXPECT_DOUBLE_EQ(c.normalise(0, 1100), 1.0);
  EXPECT_DOUBLE_EQ(c.normalise(0, 4000), 1.0);
  EXPECT_DOUBLE_EQ(c.normalise(0, 20), 0.0);
}

TEST(LbLinkHal, AdaptersDriveTheRealFirmware) {
  PtyLink l;
  ProximityCalibration cal;
  cal.no_obstacle.fill(100);
  cal.contact.fill(1100);
  LinkProximity prox(l.client, cal);
  LinkWheels wheels(l.client);
  LinkRingLeds ring(l.client);
  LinkTamLink tam(l.client);
  hal::ProximitySensors& hp = prox;
  hal::Wheels& hw = wheels;
  l.peer.set_reflected({100, 600, 1100, 2000, 50, 350, 850, 0});
  l.client.connect();
  for (int i = 0; i < 5; ++i)
    l.step([&] {
      hw.set_speed_cm_s(6.45, -20.0);
      ring.set_mask(0xA5);
    });
  EXPECT_EQ(hw.commanded_cm_s().left_cm_s, 6.45);
  EXPECT_EQ(hw.commanded_cm_s().right_cm_s, -hal::kMaxWheelSpeedCmS);  // clamped as the hal says
  EXPECT_EQ(ring.mask(), 0xA5);
  ASSERT_TRUE(l.peer.wait_until(
      [](const PicPeerState& s) { return s.out.left_sps == 500 && s.out.right_sps == -1000; }, kPeerTimeoutMs));
  EXPECT_EQ(l.peer.state().out.ring_leds, 0xA5);
  const auto r = hp.read();
  const double expect[8] = {0.0, 0.5, 1.0, 1.0, 0.0, 0.25, 0.75, 0.0};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(r[i].value, expect[i]) << i;
    EXPECT_DOUBLE_EQ(r[i].angle_rad, hal::kProximityAngleRad[i]) << i;
  }
  EXPECT_FALSE(prox.degraded());
  EXPECT_FALSE(wheels.degraded());
}

TEST(LbLinkHal, TamLinkBytesBothWays) {
  LinkClientConfig cc = test_client_config();
  cc.listen_steps = 1;  // alternate: listen, measure
  cc.proximity_steps = 1;
  PtyLink l({}, cc);
  LinkTamLink tam(l.client);
  hal::TamLink& ht = tam;
  l.client.connect();
  for (int i = 0; i < 10; ++i) ht.send_byte(static_cast<std::uint8_t>(0x10 + i));  // more than one frame holds
  l.step();
  l.step();
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.ircom_sent.size() >= 10; }, kPeerTimeoutMs));
  const auto sent = l.peer.state().ircom_sent;
  for (int i = 0; i < 10; ++i) EXPECT_EQ(sent[static_cast<std::size_t>(i)], 0x10 + i);
  l.peer.push_ircom_received(0xC3);
  l.peer.push_ircom_received(0x07);
  std::vector<std::uint8_t> got;
  for (int i = 0; i < 10 && got.size() < 2; ++i) {
    l.step();
    got.insert(got.end(), ht.received().begin(), ht.received().end());
  }
  EXPECT_EQ(got, (std::vector<std::uint8_t>{0xC3, 0x07}));
  // the ACTUATOR frames alternated the listen flag, so proximity was
  // measured on every other period and is held in between
  EXPECT_TRUE(l.step_until([&] { return l.client.prox_known(); }, 6));
}

TEST(LbLinkHal, DegradedMeansNoActuationAndNothingStale) {
  PtyLink l;
  LinkProximity prox(l.client, ProximityCalibration::full_scale());
  LinkWheels wheels(l.client);
  LinkRingLeds ring(l.client);
  LinkTamLink tam(l.client);
  l.peer.set_reflected({3000, 3000, 3000, 3000, 3000, 3000, 3000, 3000});
  l.client.connect();
  for (int i = 0; i < 3; ++i)
    l.step([&] {
      wheels.set_speed_cm_s(10.0, 10.0);
      ring.set_mask(0xFF);
    });
  EXPECT_NEAR(prox.read()[0].value, 3000.0 / 4095.0, 1e-12);
  l.peer.set_silent(true);
  ASSERT_TRUE(l.step_until([&] { return wheels.degraded(); }, 8));
  EXPECT_TRUE(prox.degraded());
  EXPECT_TRUE(ring.degraded());
  EXPECT_TRUE(tam.degraded());
  EXPECT_NE(wheels.last_error().find("silent"), std::string::npos) << wheels.last_error();
  EXPECT_EQ(wheels.commanded_cm_s().left_cm_s, 0.0);
  EXPECT_EQ(wheels.commanded_cm_s().right_cm_s, 0.0);
  EXPECT_EQ(ring.mask(), 0);
  for (const auto& r : prox.read()) EXPECT_EQ(r.value, 0.0);
  wheels.set_speed_cm_s(5.0, 5.0);  // the controller keeps going
  tam.send_byte(0x55);
  EXPECT_EQ(wheels.commanded_cm_s().left_cm_s, 0.0);
  EXPECT_TRUE(tam.received().empty());
  l.peer.set_silent(false);
  ASSERT_TRUE(l.step_until([&] { return !wheels.degraded(); }, 30)) << wheels.last_error();
  // recovered: the orders from before (or during) the fault were dropped
  EXPECT_EQ(wheels.commanded_cm_s().left_cm_s, 0.0);
  EXPECT_EQ(ring.mask(), 0);
  for (int i = 0; i < 3; ++i) l.step();
  EXPECT_TRUE(l.peer.state().ircom_sent.empty());
  EXPECT_EQ(l.peer.state().out.left_sps, 0);
  wheels.set_speed_cm_s(5.0, 5.0);
  EXPECT_EQ(wheels.commanded_cm_s().left_cm_s, 5.0);
}

}  // namespace
}  // namespace tsswarm::lb::test
