// The dsPIC link client against the REAL firmware logic (PicPeer) over a pty:
// handshake, one SENSOR in and one ACTUATOR out per step, STOP/START/RESET.
#include <gtest/gtest.h>

#include "link_test_util.hpp"

namespace tsswarm::lb::test {
namespace {

TEST(LbLinkClient, HandshakeExchangesVersionBuildIdsAndSettings) {
  PtyLink l;
  EXPECT_TRUE(l.client.degraded());  // not connected yet
  l.client.connect();
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::running);
  EXPECT_FALSE(l.client.degraded());
  EXPECT_EQ(l.client.firmware_build_id(), 0x12345678u);
  EXPECT_EQ(l.client.firmware_watchdog_ms(), 500u);  // what we asked for, in effect
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.started; }, kPeerTimeoutMs));
  const auto st = l.peer.state();
  EXPECT_TRUE(st.hello_ok);
  EXPECT_EQ(st.period_ms, kTestPeriodMs);
  EXPECT_EQ(st.watchdog_ms, 500u);
  EXPECT_EQ(l.client.counters().handshakes, 1u);
}

TEST(LbLinkClient, EachStepOneSensorInOneActuatorAppliedByTheFirmware) {
  PtyLink l;
  l.peer.set_reflected({0, 10, 200, 300, 4000, 1234, 77, 4095});
  l.client.connect();
  int fresh = 0;
  for (int i = 0; i < 12; ++i) {
    fresh += l.step([&] {
      l.client.command().left_sps = 300;
      l.client.command().right_sps = -200;
      l.client.command().ring_leds = 0x81;
      l.client.command().front_led = true;
    });
  }
  EXPECT_GE(fresh, 10);
  ASSERT_TRUE(l.peer.wait_until(
      [](const PicPeerState& s) { return s.out.left_sps == 300 && s.out.right_sps == -200; }, kPeerTimeoutMs));
  const auto st = l.peer.state();
  EXPECT_EQ(st.out.ring_leds, 0x81);
  EXPECT_TRUE(st.out.front_led);
  EXPECT_FALSE(st.out.fault);
  EXPECT_GE(st.actuator_frames, 10u);
  // readings: ambient 3000 - lit, clamped to 0..4095 by the firmware
  EXPECT_TRUE(l.client.prox_known());
  const std::array<std::uint16_t, 8> expect = {0, 10, 200, 300, 3000, 1234, 77, 3000};
  EXPECT_EQ(l.client.reflected(), expect);
  EXPECT_EQ(l.client.sensor().ambient[0], 3000u);
  EXPECT_NE(l.client.sensor().flags & EPL_SEN_STARTED, 0u);
  EXPECT_EQ(l.client.sensor().accel[0], 0);  // ADC 2048 - 2048
  const auto& n = l.client.counters();
  EXPECT_EQ(n.bad_crc, 0u);
  EXPECT_EQ(n.bad_length, 0u);
  EXPECT_EQ(n.unknown_type, 0u);
  EXPECT_EQ(n.seq_gaps, 0u);
  EXPECT_EQ(n.actuator_frames_sent, 12u);
  EXPECT_FALSE(l.client.degraded());
}

TEST(LbLinkClient, StopThenStartAgain) {
  PtyLink l;
  l.client.connect();
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().left_sps = 500; });
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 500; }, kPeerTimeoutMs));
  l.client.stop();
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::stopped);
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return !s.started; }, kPeerTimeoutMs));
  EXPECT_EQ(l.peer.state().out.left_sps, 0);
  EXPECT_EQ(l.client.command().left_sps, 0);  // the old order is forgotten
  const auto sent = l.client.counters().actuator_frames_sent;
  l.step();
  EXPECT_EQ(l.client.counters().actuator_frames_sent, sent);  // nothing sent while stopped
  l.client.start();
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::running);
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.started; }, kPeerTimeoutMs));
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().right_sps = -100; });
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.right_sps == -100; }, kPeerTimeoutMs));
}

TEST(LbLinkClient, ResetReturnsTheFirmwareToBootAndConnectRecovers) {
  PtyLink l;
  l.client.connect();
  l.step();
  l.client.reset(EPL_RESET_STATE);
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::idle);
  EXPECT_TRUE(l.client.degraded());
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return !s.hello_ok && !s.started; }, kPeerTimeoutMs));
  l.client.connect();
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::running);
  EXPECT_FALSE(l.client.degraded());
  EXPECT_TRUE(l.step_until([&] { return l.client.fresh(); }, 10));
}

TEST(LbLinkClient, ShutdownStopsTheWheels) {
  PtyLink l;
  l.client.connect();
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().left_sps = 700; });
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 700; }, kPeerTimeoutMs));
  EXPECT_TRUE(l.client.shutdown());
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return !s.started; }, kPeerTimeoutMs));
  EXPECT_EQ(l.peer.state().out.left_sps, 0);
}

}  // namespace
}  // namespace tsswarm::lb::test
