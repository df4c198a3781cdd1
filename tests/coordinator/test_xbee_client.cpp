// The XBee client through an in-memory pipe, against the scripted XBee and
// the shared golden vectors: framing edge cases, AT commands matched by
// frame ID, timeouts and retries, ND, transmit status tracking.
#include <gtest/gtest.h>

#include <set>

#include "support/scripted_xbee.hpp"
#include "tsswarm/coordinator/xbee_client.hpp"
#include "tsswarm/protocol/tam_coord_golden.h"

namespace tsswarm::coordinator::test {
namespace {

template <std::size_t N>
std::vector<std::uint8_t> vec(const std::uint8_t (&a)[N]) {
  return {a, a + N};
}

TEST(CoordXbeeFrames, TheWrapperEncodesExactlyTheGoldenWireBytes) {
  EXPECT_EQ(xbee::encode(vec(TAM_GOLDEN_AT_DN_FD)), vec(TAM_GOLDEN_AT_DN_WIRE));
  EXPECT_EQ(xbee::encode(vec(TAM_GOLDEN_TX_STATE_FD)), vec(TAM_GOLDEN_TX_STATE_WIRE));
  EXPECT_EQ(xbee::at_command(2, "DN", std::vector<std::uint8_t>{'C', 'O', 'O', 'R', 'D'}), vec(TAM_GOLDEN_AT_DN_FD));
  EXPECT_THROW(xbee::at_command(1, "N", {}), std::invalid_argument);
  EXPECT_THROW(xbee::encode(std::vector<std::uint8_t>(200, 1)), std::length_error);
  EXPECT_THROW(xbee::encode(std::vector<std::uint8_t>{}), std::length_error);
}

TEST(CoordXbeeFrames, GoldenReceivedFramesParse) {
  xbee::Decoder d;
  std::optional<std::vector<std::uint8_t>> f;
  for (const auto b : TAM_GOLDEN_AT_ND_RESPONSE_WIRE)
    if (auto g = d.feed(b)) f = g;
  ASSERT_TRUE(f);
  const auto r = xbee::parse_at_response(*f);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->command, "ND");
  const auto n = xbee::parse_node_info(r->value);
  ASSERT_TRUE(n);
  EXPECT_EQ(n->address, TAM_GOLDEN_TAM_ADDR);
  EXPECT_FALSE(n->ni.empty());
  const auto st = xbee::parse_transmit_status(vec(TAM_GOLDEN_TX_STATUS_NO_ACK_FD));
  ASSERT_TRUE(st);
  EXPECT_NE(st->delivery, 0);
  EXPECT_FALSE(xbee::parse_transmit_status(vec(TAM_GOLDEN_AT_DN_FD)));
  EXPECT_FALSE(xbee::parse_node_info(std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(xbee::address_hex(TAM_GOLDEN_TAM_ADDR), "0013a200417d1301");
}

struct ClientRig {
  MemoryPipe pipe;
  ScriptedXbee xbee{pipe.b()};
  XbeeClient client{pipe.a(), [] {
                      XbeeOptions o;
                      o.at_timeout_s = 1.0;
                      o.at_retries = 2;
                      o.transmit_timeout_s = 1.0;
                      o.transmit_retries = 2;
                      o.nd_window_s = 3.0;
                      return o;
                    }()};
  double t = 0;
  void run(double s) {
    const double end = t + s;
    while (t < end) {
      client.poll(t);
      xbee.pump();
      t += 0.01;
    }
  }
};

TEST(CoordXbeeClient, AtCommandsAreMatchedToTheirResponsesByFrameId) {
  ClientRig r;
  std::vector<std::string> got;
  r.client.at("NI", {}, [&](const auto& a) { got.push_back("NI:" + std::string(a->value.begin(), a->value.end())); });
  r.client.at("AP", {}, [&](const auto& a) { got.push_back("AP:" + std::to_string(a->value.at(0))); });
  r.client.at("XX", {}, [&](const auto& a) { got.push_back("XX:" + std::to_string(a->status)); });
  r.run(0.05);
  EXPECT_EQ(got, (std::vector<std::string>{"NI:COORD", "AP:2", "XX:2"}));
  EXPECT_EQ(r.client.pending(), 0u);
}

TEST(CoordXbeeClient, AnUnansweredAtCommandIsRetriedThenReportedAsNoAnswer) {
  ClientRig r;
  r.xbee.answer_at = false;
  int calls = 0;
  bool answered = true;
  r.client.at("AP", {}, [&](const auto& a) {
    ++calls;
    answered = a.has_value();
  });
  r.run(2.5);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(r.xbee.at_commands.size(), 3u);  // first try + 2 retries
  r.run(1.0);
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(answered);
  EXPECT_EQ(r.client.counters().at_timeouts, 3u);
  // An answer that comes too late is unmatched and counted, never misrouted.
  std::vector<std::uint8_t> late(16);
  late.resize(xb_build_at_response(late.data(), late.size(), 1, "AP", 0, nullptr, 0));
  r.xbee.send_frame(late);
  r.run(0.05);
  EXPECT_EQ(r.client.counters().unmatched_responses, 1u);
}

TEST(CoordXbeeClient, DiscoveryCollectsEveryNodeDuringItsWindow) {
  ClientRig r;
  r.xbee.nodes = {{0x0013A200417D1301ull, "TAM1"}, {0x0013A20000000002ull, "TAM2"}, {0x0013A20000000003ull, "T3"}};
  std::vector<std::string> nodes;
  bool done = false;
  r.client.on_node = [&](const xbee::NodeInfo& n) { nodes.push_back(n.ni + "@" + xbee::address_hex(n.address)); };
  r.client.discover([&] { done = true; });
  EXPECT_TRUE(r.client.discovering());
  r.client.discover();  // one at a time: ignored
  r.run(1.0);
  EXPECT_EQ(nodes, (std::vector<std::string>{"TAM1@0013a200417d1301", "TAM2@0013a20000000002", "T3@0013a20000000003"}));
  EXPECT_FALSE(done);
  EXPECT_EQ(r.xbee.nd_count, 1);
  r.run(2.5);
  EXPECT_TRUE(done);
  EXPECT_FALSE(r.client.discovering());
}

TEST(CoordXbeeClient, TransmitsAreTrackedToTheirStatusAndRetried) {
  ClientRig r;
  std::vector<std::pair<bool, int>> results;
  const auto done = [&](bool ok, std::uint8_t s) { results.push_back({ok, s}); };
  r.client.transmit(0x1234, {10, 1, 2, 3}, done);
  r.run(0.05);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].first);
  // NO_ACK twice, then delivered: 3 requests, each with its own frame ID.
  r.xbee.fail_transmits = 2;
  r.client.transmit(0x1234, {10, 4, 5, 6}, done);
  r.run(0.1);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[1].first);
  ASSERT_EQ(r.xbee.transmits.size(), 4u);
  EXPECT_NE(r.xbee.transmits[1].frame_id, r.xbee.transmits[2].frame_id);
  EXPECT_EQ(r.xbee.transmits[3].payload, (std::vector<std::uint8_t>{10, 4, 5, 6}));
  // Never delivered: the last status is reported.
  r.xbee.fail_transmits = 3;
  r.client.transmit(0x1234, {13}, done);
  r.run(0.1);
  ASSERT_EQ(results.size(), 3u);
  EXPECT_FALSE(results[2].first);
  EXPECT_EQ(results[2].second, XB_DELIVERY_NO_ACK);
  // No status at all: timed out, sent again.
  r.xbee.drop_statuses = 1;
  r.client.transmit(0x1234, {13}, done);
  r.run(0.5);
  EXPECT_EQ(results.size(), 3u);
  r.run(1.0);
  ASSERT_EQ(results.size(), 4u);
  EXPECT_TRUE(results[3].first);
  EXPECT_EQ(r.client.counters().transmit_retries, 2u + 2u + 1u);
  EXPECT_EQ(r.client.counters().transmit_failures, 1u);
}

TEST(CoordXbeeClient, FramesSplitAnywhereOrGluedTogetherDecodeTheSame) {
  ClientRig r;
  std::vector<std::vector<std::uint8_t>> got;
  r.client.on_receive = [&](const xbee::ReceivePacket& p) { got.push_back(p.data); };
  // Payload full of bytes that must be escaped.
  const std::vector<std::uint8_t> payload = {0x7E, 0x7D, 0x11, 0x13, 0x00, 0xFF};
  std::vector<std::uint8_t> fd(64);
  const xb_addr64_t a = xb_addr64_from_u64(0x0013A200417D1301ull);
  fd.resize(xb_build_rx_packet(fd.data(), fd.size(), &a, 1, payload.data(), 6));
  const auto wire = xbee::encode(fd);
  // One byte at a time.
  for (const auto b : wire) {
    r.xbee.send_raw({b});
    r.client.poll(r.t);
  }
  // Two frames in one write, with noise between.
  std::vector<std::uint8_t> two = wire;
  two.insert(two.end(), {0x00, 0x42});
  two.insert(two.end(), wire.begin(), wire.end());
  r.xbee.send_raw(two);
  r.client.poll(r.t);
  ASSERT_EQ(got.size(), 3u);
  for (const auto& g : got) EXPECT_EQ(g, payload);
  EXPECT_EQ(r.client.counters().frames_in, 3u);
}

TEST(CoordXbeeClient, AFrameCutByANewDelimiterIsDroppedAndTheNextOneKept) {
  ClientRig r;
  int got = 0;
  std::uint8_t status = 0xFF;
  r.client.on_modem_status = [&](std::uint8_t s) {
    ++got;
    status = s;
  };
  auto wire = vec(TAM_GOLDEN_MODEM_RESET_WIRE);
  std::vector<std::uint8_t> cut(wire.begin(), wire.begin() + 3);
  cut.insert(cut.end(), wire.begin(), wire.end());
  // A flipped bit: wrong checksum.
  auto bad = wire;
  bad[4] ^= 0x04;
  cut.insert(cut.end(), bad.begin(), bad.end());
  r.xbee.send_raw(cut);
  r.client.poll(0);
  EXPECT_EQ(got, 1);
  EXPECT_EQ(status, XB_MODEM_HW_RESET);
  EXPECT_EQ(r.client.counters().framing_errors, 1u);
  EXPECT_EQ(r.client.counters().checksum_errors, 1u);
}

TEST(CoordXbeeClient, FrameIdsWrapAndSkipThoseStillWaiting) {
  ClientRig r;
  r.xbee.answer_at = false;
  r.client.at("AP", {}, [](const auto&) {});  // holds ID 1 for a while
  std::set<int> ids;
  for (int i = 0; i < 300; ++i) {
    r.client.transmit(1, {1}, {});
    r.xbee.pump();
    r.client.poll(r.t);
  }
  for (const auto& tx : r.xbee.transmits) {
    EXPECT_NE(tx.frame_id, 0);
    EXPECT_NE(tx.frame_id, 1) << "ID 1 is still waiting for its AT response";
    ids.insert(tx.frame_id);
  }
  EXPECT_EQ(ids.size(), 254u);
}

}  // namespace
}  // namespace tsswarm::coordinator::test
