// The link client over the CAN transport (SocketCAN API on an AF_UNIX
// socketpair) against the REAL firmware logic with CAN fragmentation.
#include <gtest/gtest.h>

#include "link_test_util.hpp"
#include "tsswarm/lb/link/can_socket.hpp"

namespace tsswarm::lb::test {
namespace {

TEST(LbLinkOverCan, HandshakeAndStepsWithTheRealFirmware) {
  PicPeerConfig pc;
  pc.can = true;
  pc.can_robot_id = 5;
  PicPeer peer(pc);
  CanSocket bus = CanSocket::adopt(peer.take_can_fd(), "can test");
  CanLinkTransport t(bus, 5);
  EpuckLinkClient client(t, test_client_config());
  peer.set_reflected({1, 2, 3, 4, 5, 6, 7, 8});
  client.connect();
  EXPECT_EQ(client.firmware_build_id(), 0x12345678u);
  int fresh = 0;
  for (int i = 0; i < 8; ++i) {
    fresh += client.sense(kTestWaitMs);
    client.command().left_sps = -321;
    client.command().ring_leds = 0x3C;
    client.act();
  }
  EXPECT_GE(fresh, 6);
  ASSERT_TRUE(peer.wait_until([](const PicPeerState& s) { return s.out.left_sps == -321; }, kPeerTimeoutMs));
  EXPECT_EQ(peer.state().out.ring_leds, 0x3C);
  const std::array<std::uint16_t, 8> expect = {1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(client.reflected(), expect);
  EXPECT_EQ(client.counters().bad_crc, 0u);
  EXPECT_EQ(t.dropped_partials(), 0u);
}

TEST(LbLinkOverCan, CorruptedFrameIsDroppedByTheLinkCrcAfterReassembly) {
  PicPeerConfig pc;
  pc.can = true;
  PicPeer peer(pc);
  CanSocket bus = CanSocket::adopt(peer.take_can_fd(), "can test");
  CanLinkTransport t(bus, 0);
  EpuckLinkClient client(t, test_client_config());
  peer.set_reflected({50, 50, 50, 50, 50, 50, 50, 50});
  client.connect();
  peer.corrupt_next_frames_to_host(2, EPL_OFF_PAYLOAD + EPL_SENSOR_OFF_PROX, 0x01);
  for (int i = 0; i < 8; ++i) {
    client.sense(kTestWaitMs);
    if (client.prox_known()) {
      EXPECT_EQ(client.reflected()[0], 50u);
    }
    client.act();
  }
  EXPECT_EQ(client.counters().bad_crc, 2u);
  EXPECT_FALSE(client.degraded()) << client.last_error();
}

}  // namespace
}  // namespace tsswarm::lb::test
