// Faults on the link, against the REAL firmware logic: garbage and bit flips
// on the line (both directions), a silent dsPIC, a restarting one, version
// and build-id mismatches, no firmware at all; and recovery.
#include <gtest/gtest.h>

#include <random>

#include "link_test_util.hpp"

namespace tsswarm::lb::test {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const LinkError& e) {
    return e.what();
  }
  return "";
}

TEST(LbLinkFaults, GarbageOnTheLineIsSkippedAndTheLinkStaysUp) {
  PtyLink l;
  l.client.connect();
  std::mt19937 rng(7);
  std::vector<std::uint8_t> garbage(400);
  for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
  garbage[10] = EPL_SOF;  // false starts with plausible lengths
  garbage[11] = 20;
  garbage[200] = EPL_SOF;
  garbage[201] = 70;
  l.peer.inject_to_host(garbage);
  for (int i = 0; i < 15; ++i) l.step([&] { l.client.command().left_sps = 250; });
  const auto& n = l.client.counters();
  EXPECT_GT(n.discarded, 300u);
  EXPECT_GE(n.bad_crc + n.bad_length, 2u);  // the false starts
  EXPECT_FALSE(l.client.degraded()) << l.client.last_error();
  EXPECT_TRUE(l.step_until([&] { return l.client.fresh(); }, 5));
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 250; }, kPeerTimeoutMs));
}

TEST(LbLinkFaults, CorruptedSensorFramesAreNeverApplied) {
  PtyLink l;
  l.peer.set_reflected({100, 100, 100, 100, 100, 100, 100, 100});
  l.client.connect();
  ASSERT_TRUE(l.step_until([&] { return l.client.prox_known(); }, 10));
  // Flip bit 4 of prox[0]'s low byte in the next 3 SENSOR frames: applied,
  // they would read 116.
  l.peer.corrupt_next_frames_to_host(3, EPL_OFF_PAYLOAD + EPL_SENSOR_OFF_PROX, 0x10);
  for (int i = 0; i < 12; ++i) {
    l.step();
    EXPECT_EQ(l.client.reflected()[0], 100u) << "step " << i;
  }
  EXPECT_EQ(l.client.counters().bad_crc, 3u);
  EXPECT_FALSE(l.client.degraded()) << l.client.last_error();
}

TEST(LbLinkFaults, BitFlipsTowardsTheFirmwareShowInItsCounters) {
  PtyLink l;
  l.client.connect();
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().left_sps = 100; });
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 100; }, kPeerTimeoutMs));
  const auto sent = l.client.counters().actuator_frames_sent;
  ASSERT_TRUE(l.peer.wait_until([&](const PicPeerState& s) { return s.actuator_frames == sent; }, kPeerTimeoutMs));
  // Flip bit 0 of the next ACTUATOR's left-wheel byte (900 -> 901): the
  // firmware must drop the frame (CRC) and never apply it.
  l.peer.corrupt_next_bytes_from_host(1, 0x01, static_cast<int>(EPL_OFF_PAYLOAD + EPL_ACT_OFF_LEFT));
  l.step([&] { l.client.command().left_sps = 900; });
  for (int i = 0; i < 6; ++i) {
    const auto s = l.peer.state().out.left_sps;
    EXPECT_NE(s, 900);
    EXPECT_NE(s, 901);
    l.step([&] { l.client.command().left_sps = 100; });
  }
  EXPECT_EQ(l.peer.state().rx_stats.bad_crc, 1u);
  // ... and the host sees the firmware's counter in the SENSOR frames
  EXPECT_TRUE(l.step_until([&] { return l.client.firmware_errors()[EPL_ERR_BAD_CRC] == 1u; }, 10));
  EXPECT_EQ(l.client.firmware_errors_raw()[EPL_ERR_BAD_CRC], 1u);
  // the firmware counts a gap in the host's SEQ after the lost frame
  EXPECT_GE(l.client.firmware_errors()[EPL_ERR_SEQ_GAPS], 1u);
  EXPECT_GE(l.client.counters().actuator_not_applied, 1u);
  EXPECT_FALSE(l.client.degraded()) << l.client.last_error();
}

TEST(LbLinkFaults, SilentDsPicDegradesWithinBoundedStepsAndRecovers) {
  PtyLink l;
  l.client.connect();
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().left_sps = 300; });
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 300; }, kPeerTimeoutMs));
  l.peer.set_silent(true);
  int steps = 0;
  while (!l.client.degraded() && steps < 10) {
    l.step([&] { l.client.command().left_sps = 300; });
    ++steps;
  }
  ASSERT_TRUE(l.client.degraded());
  EXPECT_LE(steps, 4);  // silent_steps = 3, plus a frame possibly in flight
  EXPECT_NE(l.client.last_error().find("silent, no SENSOR frame for 3 steps"), std::string::npos)
      << l.client.last_error();
  EXPECT_NE(l.client.last_error().find(l.peer.device_path()), std::string::npos);
  l.step([&] { l.client.command().left_sps = 300; });  // the controller goes on
  EXPECT_EQ(l.client.command().left_sps, 0);            // void while degraded
  const auto sent = l.client.counters().actuator_frames_sent;
  for (int i = 0; i < 4; ++i) l.step();
  EXPECT_EQ(l.client.counters().actuator_frames_sent, sent);  // nothing stale sent
  // The firmware's watchdog stopped the wheels meanwhile.
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == 0; }, kPeerTimeoutMs));
  l.peer.set_silent(false);
  ASSERT_TRUE(l.step_until([&] { return !l.client.degraded(); }, 30)) << l.client.last_error();
  EXPECT_EQ(l.client.counters().handshakes, 2u);
  EXPECT_EQ(l.client.counters().degraded_entries, 1u);
  EXPECT_TRUE(l.step_until([&] { return l.client.fresh(); }, 10));
  // after recovery the wheels stay at 0 until the controller commands again
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.started && !s.out.fault; }, kPeerTimeoutMs));
  EXPECT_EQ(l.peer.state().out.left_sps, 0);
}

TEST(LbLinkFaults, FirmwareRestartIsDetectedAndTheSessionRebuilt) {
  PtyLink l;
  l.client.connect();
  for (int i = 0; i < 3; ++i) l.step([&] { l.client.command().right_sps = 400; });
  l.peer.restart();
  ASSERT_TRUE(l.step_until([&] { return l.client.counters().firmware_restarts == 1; }, 20));
  ASSERT_TRUE(l.step_until([&] { return !l.client.degraded(); }, 30)) << l.client.last_error();
  EXPECT_NE(l.client.last_error().find("restarted (unsolicited HELLO)"), std::string::npos) << l.client.last_error();
  EXPECT_EQ(l.client.counters().handshakes, 2u);
  ASSERT_TRUE(l.peer.wait_until([](const PicPeerState& s) { return s.started; }, kPeerTimeoutMs));
  EXPECT_EQ(l.peer.state().restarts, 1u);
}

TEST(LbLinkFaults, VersionMismatchIsAClearPermanentError) {
  PtyLink l;
  l.peer.set_hello_version(2);
  const std::string e = error_of([&] { l.client.connect(); });
  EXPECT_NE(e.find("speaks link protocol version 2, this host speaks 1"), std::string::npos) << e;
  EXPECT_NE(e.find(l.peer.device_path()), std::string::npos) << e;
  EXPECT_EQ(l.client.state(), EpuckLinkClient::State::failed);
  EXPECT_TRUE(l.client.degraded());
  for (int i = 0; i < 4; ++i) l.step([&] { l.client.command().left_sps = 999; });
  EXPECT_EQ(l.client.counters().actuator_frames_sent, 0u);
  EXPECT_FALSE(l.peer.state().started);
}

TEST(LbLinkFaults, BuildIdMismatchIsNamed) {
  LinkClientConfig cc = test_client_config();
  cc.expected_firmware_build_id = 0xDEADBEEFu;
  PtyLink l({}, cc);
  const std::string e = error_of([&] { l.client.connect(); });
  EXPECT_NE(e.find("firmware build id 0x12345678, configuration expects 0xDEADBEEF"), std::string::npos) << e;
}

TEST(LbLinkFaults, NoFirmwareAnsweringIsABoundedClearError) {
  LinkClientConfig cc = test_client_config();
  cc.attempts = 2;
  cc.reply_timeout_ms = 50;
  PicPeerConfig pc;
  pc.announce_at_boot = false;
  PtyLink l(pc, cc);
  l.peer.set_silent(true);
  const std::string e = error_of([&] { l.client.connect(); });
  EXPECT_NE(e.find("no answer to HELLO/START after 2 attempts"), std::string::npos) << e;
  EXPECT_TRUE(l.client.degraded());
  // the dsPIC comes up later: the step loop's HELLO retries find it
  l.peer.set_silent(false);
  ASSERT_TRUE(l.step_until([&] { return !l.client.degraded(); }, 30)) << l.client.last_error();
  EXPECT_TRUE(l.step_until([&] { return l.client.fresh(); }, 10));
}

TEST(LbLinkFaults, AFrameCutShortIsFlushedWhenTheLineGoesIdle) {
  PtyLink l;
  l.client.connect();
  ASSERT_TRUE(l.step_until([&] { return l.client.fresh(); }, 10));
  l.peer.set_silent(true);
  l.step();  // whatever was in flight
  l.peer.inject_to_host({EPL_SOF, 67, EPL_T_SENSOR, 0x33, 1, 2, 3, 4, 5});  // a SENSOR cut after 5 bytes
  const auto before = l.client.counters().bad_length;
  for (int i = 0; i < 4; ++i) l.step();
  EXPECT_EQ(l.client.counters().bad_length, before + 1);
  EXPECT_TRUE(l.client.degraded());
}

}  // namespace
}  // namespace tsswarm::lb::test
