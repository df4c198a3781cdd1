// CanSocket + CanLinkTransport over an AF_UNIX socketpair carrying
// struct can_frame records (this kernel has no vcan).
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <vector>

#include "tsswarm/lb/link/can_socket.hpp"
#include "tsswarm/lb/link/link_error.hpp"
#include "tsswarm/protocol/epuck_link_golden.h"

namespace tsswarm::lb {
namespace {

struct CanPair {
  CanPair() {
    int sv[2];
    EXPECT_EQ(socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv), 0);
    host = std::make_unique<CanSocket>(CanSocket::adopt(sv[0], "can test"));
    far = sv[1];
  }
  ~CanPair() { ::close(far); }
  void far_send(std::uint32_t id, const std::uint8_t* data, std::uint8_t dlc) const {
    can_frame f{};
    f.can_id = id;
    f.can_dlc = dlc;
    std::copy(data, data + dlc, f.data);
    ASSERT_EQ(::send(far, &f, sizeof f, 0), static_cast<ssize_t>(sizeof f));
  }
  void far_send_frame(std::uint32_t id, const std::vector<std::uint8_t>& frame, int skip_index = -1) const {
    const auto len = static_cast<std::uint16_t>(frame.size());
    for (std::uint8_t i = 0; i < epl_can_fragment_count(len); ++i) {
      std::uint8_t d[8];
      const std::uint8_t dlc = epl_can_fragment(frame.data(), len, i, d);
      if (i != skip_index) far_send(id, d, dlc);
    }
  }
  std::unique_ptr<CanSocket> host;
  int far = -1;
};

std::vector<std::uint8_t> read_all(CanLinkTransport& t, std::size_t want) {
  std::vector<std::uint8_t> got;
  for (int tries = 0; tries < 50 && got.size() < want; ++tries) {
    std::uint8_t b[128];
    const std::size_t n = t.read_some(b, 100);
    got.insert(got.end(), b, b + n);
  }
  return got;
}

TEST(LbLinkCanTransport, WriteFragmentsOneFrameWithTheRobotsId) {
  CanPair p;
  CanLinkTransport t(*p.host, 3);
  EXPECT_EQ(t.tx_id(), 0x103u);
  EXPECT_EQ(t.rx_id(), 0x183u);
  const std::vector<std::uint8_t> hello = EPL_GOLDEN_HELLO_BYTES;
  t.write(hello);
  epl_can_reasm_t r;
  epl_can_reasm_init(&r);
  std::uint8_t done = 0;
  int fragments = 0;
  while (done == 0 && fragments < 20) {
    can_frame f{};
    ASSERT_EQ(::recv(p.far, &f, sizeof f, 0), static_cast<ssize_t>(sizeof f));
    EXPECT_EQ(f.can_id, 0x103u);
    ++fragments;
    done = epl_can_reassemble(&r, f.data, f.can_dlc);
  }
  EXPECT_EQ(fragments, 2);  // 14 bytes = 7 + 7
  ASSERT_EQ(done, hello.size());
  EXPECT_EQ(std::vector<std::uint8_t>(r.buf, r.buf + done), hello);
}

TEST(LbLinkCanTransport, ReassemblesAndIgnoresForeignIds) {
  CanPair p;
  CanLinkTransport t(*p.host, 3);
  const std::vector<std::uint8_t> sensor = EPL_GOLDEN_SENSOR_BYTES;
  const std::uint8_t junk[8] = {0x00, 1, 2, 3, 4, 5, 6, 7};
  p.far_send(0x184, junk, 8);    // another robot
  p.far_send(0x103, junk, 8);    // towards the firmware, not for us
  p.far_send(0x183 | CAN_RTR_FLAG, junk, 0);
  p.far_send_frame(0x183, sensor);
  EXPECT_EQ(read_all(t, sensor.size()), sensor);
  EXPECT_EQ(t.foreign_frames(), 3u);
  EXPECT_EQ(t.dropped_partials(), 0u);
}

TEST(LbLinkCanTransport, LostFragmentDropsOnlyThatFrame) {
  CanPair p;
  CanLinkTransport t(*p.host, 0);
  const std::vector<std::uint8_t> sensor = EPL_GOLDEN_SENSOR_BYTES;
  const std::vector<std::uint8_t> hello = EPL_GOLDEN_HELLO_BYTES;
  p.far_send_frame(0x180, sensor, 5);  // fragment 5 lost
  p.far_send_frame(0x180, hello);
  EXPECT_EQ(read_all(t, hello.size()), hello);
  EXPECT_EQ(t.dropped_partials(), 1u);
}

TEST(LbLinkCanTransport, RejectsWritesThatAreNotOneFrame) {
  CanPair p;
  CanLinkTransport t(*p.host, 0);
  const std::vector<std::uint8_t> tiny = {0xA5, 0x00};
  try {
    t.write(tiny);
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("is not one link frame"), std::string::npos) << e.what();
  }
}

TEST(LbLinkCanSocket, RecordOfWrongSizeIsAnError) {
  CanPair p;
  const std::uint8_t b[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::send(p.far, b, sizeof b, 0), 5);
  can_frame f{};
  try {
    (void)p.host->receive(f, 100);
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("can test: record of 5 bytes"), std::string::npos) << e.what();
  }
}

TEST(LbLinkCanSocket, TimeoutAndHangUp) {
  CanPair p;
  can_frame f{};
  EXPECT_FALSE(p.host->receive(f, 10));
  ::shutdown(p.far, SHUT_RDWR);
  EXPECT_THROW((void)p.host->receive(f, 100), LinkError);
}

TEST(LbLinkCanSocket, MissingInterfaceIsNamed) {
  try {
    CanSocket s("nocan7");
    FAIL() << "no error";
  } catch (const LinkError& e) {
    EXPECT_NE(std::string(e.what()).find("can nocan7"), std::string::npos) << e.what();
  }
}

TEST(LbLinkCanTransport, RobotIdOutOfRange) {
  CanPair p;
  EXPECT_THROW(CanLinkTransport(*p.host, 200), LinkError);
}

}  // namespace
}  // namespace tsswarm::lb
