// XBee API frame layer (protocol/include/tsswarm/protocol/xbee_api.h): every
// frame type against the golden vectors, escaping, decoder faults.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "tsswarm/protocol/tam_coord_golden.h"
#include "tsswarm/protocol/xbee_api.h"

namespace {

using Bytes = std::vector<uint8_t>;

template <size_t N>
Bytes B(const uint8_t (&a)[N]) {
  return Bytes(a, a + N);
}

Bytes encode(const Bytes& fd) {
  Bytes out(XB_ENCODED_MAX(fd.size()));
  size_t n = xb_encode(out.data(), out.size(), fd.data(), static_cast<uint16_t>(fd.size()));
  out.resize(n);
  return out;
}

// Feeds bytes; returns the frames decoded.
std::vector<Bytes> decode(xb_decoder_t& d, const Bytes& wire) {
  std::vector<Bytes> frames;
  for (uint8_t b : wire) {
    if (xb_decoder_push(&d, b)) frames.emplace_back(d.buf, d.buf + d.len);
  }
  return frames;
}

TEST(XbeeApi, ChecksumMatchesDigiExample) {
  // Digi's documented AT command example: 7E 00 04 08 52 4E 4A 0D (NJ, frame ID 0x52)
  const uint8_t fd[] = {0x08, 0x52, 0x4E, 0x4A};
  EXPECT_EQ(xb_checksum(fd, 4), 0x0D);
  EXPECT_EQ(encode(Bytes(fd, fd + 4)), (Bytes{0x7E, 0x00, 0x04, 0x08, 0x52, 0x4E, 0x4A, 0x0D}));
}

TEST(XbeeApi, EncodesEveryGoldenFrame) {
  EXPECT_EQ(encode(B(TAM_GOLDEN_AT_ID_FD)), B(TAM_GOLDEN_AT_ID_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_AT_DN_FD)), B(TAM_GOLDEN_AT_DN_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_AT_DN_RESPONSE_FD)), B(TAM_GOLDEN_AT_DN_RESPONSE_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_TX_STATE_FD)), B(TAM_GOLDEN_TX_STATE_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_RX_SET_LEDS_FD)), B(TAM_GOLDEN_RX_SET_LEDS_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_TX_STATUS_OK_FD)), B(TAM_GOLDEN_TX_STATUS_OK_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_MODEM_RESET_FD)), B(TAM_GOLDEN_MODEM_RESET_WIRE));
  EXPECT_EQ(encode(B(TAM_GOLDEN_AT_ND_RESPONSE_FD)), B(TAM_GOLDEN_AT_ND_RESPONSE_WIRE));
}

TEST(XbeeApi, EscapesAllFourSpecialBytesIncludingLengthAndChecksum) {
  for (uint8_t special : {uint8_t{0x7E}, uint8_t{0x7D}, uint8_t{0x11}, uint8_t{0x13}}) {
    EXPECT_TRUE(xb_needs_escape(special));
    Bytes fd{0x8A, special};
    Bytes w = encode(fd);
    ASSERT_GE(w.size(), 6u);
    EXPECT_EQ(w[4], 0x7D);
    EXPECT_EQ(w[5], special ^ 0x20);
    // no raw special byte after the delimiter
    for (size_t i = 1; i < w.size(); ++i) {
      if (w[i - 1] != 0x7D) {
        EXPECT_FALSE(w[i] == 0x7E || w[i] == 0x11 || w[i] == 0x13) << i;
      }
    }
    xb_decoder_t d;
    xb_decoder_init(&d);
    auto frames = decode(d, w);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0], fd);
  }
  EXPECT_FALSE(xb_needs_escape(0x20));
  // a length byte that must be escaped: 0x11 = 17 bytes of frame data
  Bytes fd17(17, 0x01);
  fd17[0] = 0x90;
  Bytes w = encode(fd17);
  EXPECT_EQ(w[1], 0x00);
  EXPECT_EQ(w[2], 0x7D);
  EXPECT_EQ(w[3], 0x31);
  // a checksum that must be escaped: 0xFF - 0x81 = 0x7E
  Bytes fdc{0x81};
  Bytes wc = encode(fdc);
  EXPECT_EQ(wc, (Bytes{0x7E, 0x00, 0x01, 0x81, 0x7D, 0x5E}));
}

TEST(XbeeApi, EncodeRefusesWhatDoesNotFit) {
  uint8_t out[8];
  Bytes fd{0x08, 0x01, 'I', 'D', 0x7E};  // needs 1+2+6+1 = 10 bytes
  EXPECT_EQ(xb_encode(out, sizeof out, fd.data(), 5), 0u);
  EXPECT_EQ(xb_encode(out, sizeof out, fd.data(), 0), 0u);
  Bytes big(XB_MAX_FRAME_DATA + 1, 0);
  Bytes o(XB_ENCODED_MAX(big.size()));
  EXPECT_EQ(xb_encode(o.data(), o.size(), big.data(), static_cast<uint16_t>(big.size())), 0u);
}

TEST(XbeeApi, DecodesEveryGoldenFrameBackToBack) {
  Bytes stream;
  std::vector<Bytes> want;
  auto add = [&](Bytes fd, Bytes wire) {
    want.push_back(fd);
    stream.insert(stream.end(), wire.begin(), wire.end());
  };
  add(B(TAM_GOLDEN_AT_DN_RESPONSE_FD), B(TAM_GOLDEN_AT_DN_RESPONSE_WIRE));
  add(B(TAM_GOLDEN_RX_SET_LEDS_FD), B(TAM_GOLDEN_RX_SET_LEDS_WIRE));
  add(B(TAM_GOLDEN_RX_WRITE_ROBOT_FD), B(TAM_GOLDEN_RX_WRITE_ROBOT_WIRE));
  add(B(TAM_GOLDEN_TX_STATUS_NO_ACK_FD), B(TAM_GOLDEN_TX_STATUS_NO_ACK_WIRE));
  add(B(TAM_GOLDEN_MODEM_RESET_FD), B(TAM_GOLDEN_MODEM_RESET_WIRE));
  add(B(TAM_GOLDEN_TX_STATE_FD), B(TAM_GOLDEN_TX_STATE_WIRE));
  xb_decoder_t d;
  xb_decoder_init(&d);
  EXPECT_EQ(decode(d, stream), want);
  EXPECT_EQ(d.frames, want.size());
  EXPECT_EQ(d.bad_checksum + d.oversize + d.bad_escape + d.truncated + d.dropped, 0u);
}

TEST(XbeeApi, ResynchronisesAfterGarbage) {
  xb_decoder_t d;
  xb_decoder_init(&d);
  Bytes garbage{0x00, 0xFF, 0x7D, 0x42, 0x13, 0x99};
  Bytes stream = garbage;
  Bytes w = B(TAM_GOLDEN_RX_SET_LEDS_WIRE);
  stream.insert(stream.end(), w.begin(), w.end());
  auto frames = decode(d, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0], B(TAM_GOLDEN_RX_SET_LEDS_FD));
  EXPECT_EQ(d.dropped, garbage.size());
}

TEST(XbeeApi, TruncatedFrameIsCountedAndTheNextOneDecodes) {
  xb_decoder_t d;
  xb_decoder_init(&d);
  Bytes w = B(TAM_GOLDEN_TX_STATE_WIRE);
  Bytes stream(w.begin(), w.begin() + 9);  // cut in the middle of the data
  Bytes ok = B(TAM_GOLDEN_MODEM_RESET_WIRE);
  stream.insert(stream.end(), ok.begin(), ok.end());
  auto frames = decode(d, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0], B(TAM_GOLDEN_MODEM_RESET_FD));
  EXPECT_EQ(d.truncated, 1u);
  EXPECT_EQ(d.bad_checksum, 0u);
}

TEST(XbeeApi, BadChecksumIsCountedAndDropped) {
  xb_decoder_t d;
  xb_decoder_init(&d);
  Bytes w = B(TAM_GOLDEN_AT_ID_WIRE);
  w.back() ^= 0x01;
  EXPECT_TRUE(decode(d, w).empty());
  EXPECT_EQ(d.bad_checksum, 1u);
  // a flipped data byte is caught too
  Bytes w2 = B(TAM_GOLDEN_AT_ID_WIRE);
  w2[5] ^= 0x04;
  EXPECT_TRUE(decode(d, w2).empty());
  EXPECT_EQ(d.bad_checksum, 2u);
  EXPECT_EQ(decode(d, B(TAM_GOLDEN_AT_ID_WIRE)).size(), 1u);
}

TEST(XbeeApi, OversizeAndZeroLengthAreRefused) {
  xb_decoder_t d;
  xb_decoder_init(&d);
  EXPECT_TRUE(decode(d, Bytes{0x7E, 0x00, 0x00, 0xFF}).empty());
  EXPECT_EQ(d.oversize, 1u);
  EXPECT_TRUE(decode(d, Bytes{0x7E, 0x00, XB_MAX_FRAME_DATA + 1, 0x90}).empty());
  EXPECT_EQ(d.oversize, 2u);
  EXPECT_TRUE(decode(d, Bytes{0x7E, 0xFF, 0xFF}).empty());
  EXPECT_EQ(d.oversize, 3u);
  // the bytes of a refused frame are dropped while hunting; a later frame is fine
  EXPECT_EQ(decode(d, B(TAM_GOLDEN_MODEM_RESET_WIRE)).size(), 1u);
}

TEST(XbeeApi, BadEscapeIsCounted) {
  xb_decoder_t d;
  xb_decoder_init(&d);
  // 0x7D followed by 0x41 (0x41 ^ 0x20 = 0x61 is not a special byte)
  EXPECT_TRUE(decode(d, Bytes{0x7E, 0x00, 0x02, 0x8A, 0x7D, 0x41, 0x00}).empty());
  EXPECT_EQ(d.bad_escape, 1u);
  // 0x7D followed by a delimiter: the frame is truncated, the new one decodes
  Bytes s{0x7E, 0x00, 0x02, 0x7D};
  Bytes ok = B(TAM_GOLDEN_MODEM_RESET_WIRE);
  s.insert(s.end(), ok.begin(), ok.end());
  EXPECT_EQ(decode(d, s).size(), 1u);
  EXPECT_EQ(d.truncated, 1u);
}

TEST(XbeeApi, EveryPrefixOfAFrameDecodesNothingAndNeverOverruns) {
  Bytes w = B(TAM_GOLDEN_AT_ND_RESPONSE_WIRE);
  for (size_t cut = 1; cut < w.size(); ++cut) {
    xb_decoder_t d;
    xb_decoder_init(&d);
    EXPECT_TRUE(decode(d, Bytes(w.begin(), w.begin() + static_cast<long>(cut))).empty()) << cut;
  }
}

TEST(XbeeApi, BuildsAndParsesAtCommand) {
  uint8_t fd[32];
  const uint8_t param[] = {0x2A, 0x12};
  uint16_t n = xb_build_at_command(fd, sizeof fd, 1, "ID", param, 2);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_AT_ID_FD));
  xb_at_command_t c;
  ASSERT_TRUE(xb_parse_at_command(fd, n, &c));
  EXPECT_EQ(c.frame_id, 1);
  EXPECT_EQ(c.cmd[0], 'I');
  EXPECT_EQ(c.cmd[1], 'D');
  ASSERT_EQ(c.param_len, 2);
  EXPECT_EQ(c.param[1], 0x12);
  EXPECT_EQ(xb_build_at_command(fd, 4, 1, "ID", param, 2), 0u);
  EXPECT_FALSE(xb_parse_at_command(fd, 3, &c));
  EXPECT_FALSE(xb_parse_at_command(B(TAM_GOLDEN_AT_DN_RESPONSE_FD).data(), 15, &c));
}

TEST(XbeeApi, BuildsAndParsesAtResponseWithNode) {
  uint8_t fd[32];
  xb_addr64_t coord = xb_addr64_from_u64(TAM_GOLDEN_COORD_ADDR);
  uint8_t node[16];
  uint16_t nn = xb_build_node(node, sizeof node, 0xFFFE, &coord, "", 0);
  ASSERT_EQ(nn, 11u);  // MY, address, empty NI + NUL
  // the DN answer carries MY + address only
  uint16_t n = xb_build_at_response(fd, sizeof fd, 2, "DN", XB_AT_STATUS_OK, node, 10);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_AT_DN_RESPONSE_FD));
  xb_at_response_t r;
  ASSERT_TRUE(xb_parse_at_response(fd, n, &r));
  EXPECT_EQ(r.frame_id, 2);
  EXPECT_EQ(r.status, XB_AT_STATUS_OK);
  xb_node_t nd;
  ASSERT_TRUE(xb_parse_node(r.data, r.data_len, &nd));
  EXPECT_EQ(xb_addr64_to_u64(&nd.addr), TAM_GOLDEN_COORD_ADDR);
  EXPECT_EQ(nd.my, 0xFFFE);
  EXPECT_EQ(nd.ni_len, 0);
  xb_at_response_t e;
  ASSERT_TRUE(xb_parse_at_response(TAM_GOLDEN_AT_DN_ERROR_FD, sizeof TAM_GOLDEN_AT_DN_ERROR_FD, &e));
  EXPECT_EQ(e.status, XB_AT_STATUS_ERROR);
  EXPECT_EQ(e.data_len, 0);
  EXPECT_FALSE(xb_parse_at_response(fd, 4, &r));
}

TEST(XbeeApi, ParsesNodeDiscoverResponse) {
  xb_at_response_t r;
  ASSERT_TRUE(xb_parse_at_response(TAM_GOLDEN_AT_ND_RESPONSE_FD, sizeof TAM_GOLDEN_AT_ND_RESPONSE_FD, &r));
  EXPECT_EQ(r.cmd[0], 'N');
  xb_node_t n;
  ASSERT_TRUE(xb_parse_node(r.data, r.data_len, &n));
  EXPECT_STREQ(n.ni, "TAM1");
  EXPECT_EQ(n.ni_len, 4);
  EXPECT_EQ(xb_addr64_to_u64(&n.addr), TAM_GOLDEN_TAM_ADDR);
  EXPECT_TRUE(n.has_tail);
  EXPECT_EQ(n.device_type, 1);
  EXPECT_EQ(n.profile, 0xC105);
  EXPECT_EQ(n.manufacturer, 0x101E);
  // built the same way
  uint8_t node[40];
  xb_addr64_t tam = xb_addr64_from_u64(TAM_GOLDEN_TAM_ADDR);
  uint16_t len = xb_build_node(node, sizeof node, 0xFFFE, &tam, "TAM1", 1);
  EXPECT_EQ(Bytes(node, node + len), B(TAM_GOLDEN_ND_NODE));
}

TEST(XbeeApi, RejectsMalformedNodePayloads) {
  xb_node_t n;
  Bytes nd = B(TAM_GOLDEN_ND_NODE);
  EXPECT_FALSE(xb_parse_node(nd.data(), 9, &n));                                     // short address
  EXPECT_FALSE(xb_parse_node(nd.data(), 13, &n));                                    // NI without NUL
  EXPECT_FALSE(xb_parse_node(nd.data(), static_cast<uint16_t>(nd.size() - 1), &n));  // short tail
  Bytes longni(10, 0);
  longni.insert(longni.end(), 21, 'x');
  longni.push_back(0);
  EXPECT_FALSE(xb_parse_node(longni.data(), static_cast<uint16_t>(longni.size()), &n));
  uint8_t out[64];
  xb_addr64_t a = xb_addr64_from_u64(1);
  EXPECT_EQ(xb_build_node(out, sizeof out, 0, &a, "123456789012345678901", 0), 0u);
}

TEST(XbeeApi, BuildsAndParsesTransmitRequest) {
  uint8_t fd[64];
  xb_addr64_t coord = xb_addr64_from_u64(TAM_GOLDEN_COORD_ADDR);
  uint16_t n = xb_build_tx_request(fd, sizeof fd, 3, &coord, 0, 0, TAM_GOLDEN_STATE_MSG, sizeof TAM_GOLDEN_STATE_MSG);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_TX_STATE_FD));
  xb_tx_request_t t;
  ASSERT_TRUE(xb_parse_tx_request(fd, n, &t));
  EXPECT_EQ(t.frame_id, 3);
  EXPECT_EQ(xb_addr64_to_u64(&t.dest), TAM_GOLDEN_COORD_ADDR);
  EXPECT_EQ(t.dest16, 0xFFFE);
  EXPECT_EQ(t.data_len, sizeof TAM_GOLDEN_STATE_MSG);
  EXPECT_EQ(0, std::memcmp(t.data, TAM_GOLDEN_STATE_MSG, t.data_len));
  EXPECT_FALSE(xb_parse_tx_request(fd, 13, &t));
  EXPECT_EQ(xb_build_tx_request(fd, 20, 3, &coord, 0, 0, TAM_GOLDEN_STATE_MSG, 10), 0u);
  // broadcast address round trip
  xb_addr64_t bc = xb_addr64_from_u64(0x000000000000FFFFull);
  EXPECT_EQ(bc.b[6], 0xFF);
  EXPECT_EQ(bc.b[5], 0x00);
  EXPECT_TRUE(xb_addr64_equal(&bc, &bc));
  EXPECT_FALSE(xb_addr64_equal(&bc, &coord));
}

TEST(XbeeApi, BuildsAndParsesTransmitStatus) {
  uint8_t fd[16];
  uint16_t n = xb_build_tx_status(fd, sizeof fd, 3, 2, XB_DELIVERY_NO_ACK, 0);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_TX_STATUS_NO_ACK_FD));
  xb_tx_status_t s;
  ASSERT_TRUE(xb_parse_tx_status(TAM_GOLDEN_TX_STATUS_OK_FD, sizeof TAM_GOLDEN_TX_STATUS_OK_FD, &s));
  EXPECT_EQ(s.frame_id, 3);
  EXPECT_EQ(s.delivery, XB_DELIVERY_OK);
  ASSERT_TRUE(xb_parse_tx_status(fd, n, &s));
  EXPECT_EQ(s.retries, 2);
  EXPECT_EQ(s.delivery, XB_DELIVERY_NO_ACK);
  EXPECT_FALSE(xb_parse_tx_status(fd, 6, &s));
  EXPECT_EQ(xb_build_tx_status(fd, 6, 3, 0, 0, 0), 0u);
}

TEST(XbeeApi, BuildsAndParsesReceivePacket) {
  uint8_t fd[64];
  xb_addr64_t coord = xb_addr64_from_u64(TAM_GOLDEN_COORD_ADDR);
  const uint8_t msg[] = {10, 0x11, 0x7D, 0xFF};
  uint16_t n = xb_build_rx_packet(fd, sizeof fd, &coord, 0x01, msg, 4);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_RX_SET_LEDS_FD));
  xb_rx_packet_t p;
  ASSERT_TRUE(xb_parse_rx_packet(fd, n, &p));
  EXPECT_EQ(xb_addr64_to_u64(&p.src), TAM_GOLDEN_COORD_ADDR);
  EXPECT_EQ(p.options, 0x01);
  EXPECT_EQ(p.data_len, 4);
  EXPECT_EQ(p.data[2], 0x7D);
  EXPECT_FALSE(xb_parse_rx_packet(fd, 11, &p));
  EXPECT_FALSE(xb_parse_rx_packet(TAM_GOLDEN_TX_STATE_FD, sizeof TAM_GOLDEN_TX_STATE_FD, &p));
}

TEST(XbeeApi, BuildsAndParsesModemStatus) {
  uint8_t fd[4];
  uint16_t n = xb_build_modem_status(fd, sizeof fd, XB_MODEM_HW_RESET);
  EXPECT_EQ(Bytes(fd, fd + n), B(TAM_GOLDEN_MODEM_RESET_FD));
  uint8_t st = 0xAA;
  ASSERT_TRUE(xb_parse_modem_status(fd, n, &st));
  EXPECT_EQ(st, XB_MODEM_HW_RESET);
  EXPECT_FALSE(xb_parse_modem_status(fd, 3, &st));
  EXPECT_EQ(xb_build_modem_status(fd, 1, 0), 0u);
}

}  // namespace
