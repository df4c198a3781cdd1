// TAM <-> coordinator messages (protocol/include/tsswarm/protocol/tam_coord.h).
#include <gtest/gtest.h>

#include <vector>

#include "tsswarm/protocol/tam_coord.h"
#include "tsswarm/protocol/tam_coord_golden.h"

namespace {

using Bytes = std::vector<uint8_t>;

const uint8_t* rx_data(const uint8_t* fd) { return fd + XB_RX_OFF_DATA; }

TEST(TamCoord, CurrentStateMatchesGoldenAndRoundTrips) {
  tam_state_msg_t s{};
  s.r = 255;
  s.g = 0x13;
  s.b = 0;
  s.present = 1;
  s.battery_mv = 3700;
  s.robot_byte = 0x10;
  s.robot_count = 5;
  s.flags = TAM_STATE_FLAG_BOOT;
  uint8_t out[TAM_STATE_LEN];
  ASSERT_EQ(tam_coord_pack_state(out, &s), TAM_STATE_LEN);
  EXPECT_EQ(Bytes(out, out + TAM_STATE_LEN), Bytes(TAM_GOLDEN_STATE_MSG, TAM_GOLDEN_STATE_MSG + 10));
  // battery big-endian: 3700 = 0x0E74
  EXPECT_EQ(out[TAM_STATE_OFF_BATTERY], 0x0E);
  EXPECT_EQ(out[TAM_STATE_OFF_BATTERY + 1], 0x74);
  tam_state_msg_t v{};
  ASSERT_TRUE(tam_coord_unpack_state(out, TAM_STATE_LEN, &v));
  EXPECT_EQ(v.battery_mv, 3700);
  EXPECT_EQ(v.robot_count, 5);
  EXPECT_EQ(v.flags, TAM_STATE_FLAG_BOOT);
  EXPECT_EQ(v.extended, 1);
}

TEST(TamCoord, AcceptsTheOriginalEightByteState) {
  const uint8_t orig[8] = {0, 1, 2, 3, 0, 0x10, 0x00, 0x42};
  tam_state_msg_t v{};
  ASSERT_TRUE(tam_coord_unpack_state(orig, 8, &v));
  EXPECT_EQ(v.battery_mv, 0x1000);
  EXPECT_EQ(v.robot_byte, 0x42);
  EXPECT_EQ(v.extended, 0);
  EXPECT_EQ(v.robot_count, 0);
}

TEST(TamCoord, RejectsMalformedState) {
  uint8_t m[TAM_STATE_LEN];
  Bytes g(TAM_GOLDEN_STATE_MSG, TAM_GOLDEN_STATE_MSG + 10);
  std::copy(g.begin(), g.end(), m);
  tam_state_msg_t v{};
  EXPECT_FALSE(tam_coord_unpack_state(m, 9, &v));
  EXPECT_EQ(tam_coord_check(m, 9), TAM_COORD_BAD_LENGTH);
  m[TAM_STATE_OFF_PRESENT] = 2;
  EXPECT_EQ(tam_coord_check(m, TAM_STATE_LEN), TAM_COORD_BAD_FLAGS);
  EXPECT_FALSE(tam_coord_unpack_state(m, TAM_STATE_LEN, &v));
}

TEST(TamCoord, SetLedsFromGoldenReceiveFrame) {
  uint8_t rgb[3] = {0, 0, 0};
  const uint8_t* d = rx_data(TAM_GOLDEN_RX_SET_LEDS_FD);
  ASSERT_TRUE(tam_coord_unpack_set_leds(d, 4, rgb));
  EXPECT_EQ(rgb[0], 0x11);
  EXPECT_EQ(rgb[1], 0x7D);
  EXPECT_EQ(rgb[2], 0xFF);
  uint8_t out[4];
  ASSERT_EQ(tam_coord_pack_set_leds(out, 0x11, 0x7D, 0xFF), TAM_SET_LEDS_LEN);
  EXPECT_EQ(Bytes(out, out + 4), Bytes(d, d + 4));
  EXPECT_FALSE(tam_coord_unpack_set_leds(d, 3, rgb));
  EXPECT_EQ(tam_coord_check(d, 5), TAM_COORD_BAD_LENGTH);
}

TEST(TamCoord, WriteRobotAndItsSilenceVariant) {
  uint8_t out[TAM_WRITE_LEN];
  ASSERT_EQ(tam_coord_pack_write_robot(out, 0x7F), TAM_WRITE_ORIGINAL_LEN);
  EXPECT_EQ(Bytes(out, out + 2), Bytes(rx_data(TAM_GOLDEN_RX_WRITE_ROBOT_FD), rx_data(TAM_GOLDEN_RX_WRITE_ROBOT_FD) + 2));
  tam_write_msg_t w{};
  ASSERT_TRUE(tam_coord_unpack_write_robot(out, 2, &w));
  EXPECT_EQ(w.byte, 0x7F);
  EXPECT_EQ(w.silence, 0);
  ASSERT_EQ(tam_coord_pack_silence_robot(out), TAM_WRITE_LEN);
  EXPECT_EQ(Bytes(out, out + 3), Bytes(rx_data(TAM_GOLDEN_RX_SILENCE_ROBOT_FD), rx_data(TAM_GOLDEN_RX_SILENCE_ROBOT_FD) + 3));
  ASSERT_TRUE(tam_coord_unpack_write_robot(out, 3, &w));
  EXPECT_EQ(w.silence, 1);
  // 3-byte form without the flag = a plain write
  const uint8_t plain[3] = {12, 0x10, 0x00};
  ASSERT_TRUE(tam_coord_unpack_write_robot(plain, 3, &w));
  EXPECT_EQ(w.silence, 0);
  EXPECT_EQ(w.byte, 0x10);
  // unknown flag bits are refused
  const uint8_t bad[3] = {12, 0x10, 0x02};
  EXPECT_EQ(tam_coord_check(bad, 3), TAM_COORD_BAD_FLAGS);
  EXPECT_FALSE(tam_coord_unpack_write_robot(bad, 3, &w));
  EXPECT_EQ(tam_coord_check(plain, 1), TAM_COORD_BAD_LENGTH);
}

TEST(TamCoord, ShutdownDiagRequestAndUnknownTypes) {
  uint8_t out[2];
  ASSERT_EQ(tam_coord_pack_shutdown(out), 1u);
  EXPECT_EQ(out[0], rx_data(TAM_GOLDEN_RX_SHUTDOWN_FD)[0]);
  EXPECT_EQ(tam_coord_check(out, 1), TAM_COORD_OK);
  EXPECT_EQ(tam_coord_check(out, 2), TAM_COORD_BAD_LENGTH);
  ASSERT_EQ(tam_coord_pack_get_diag(out), 1u);
  EXPECT_EQ(out[0], TAM_COORD_GET_DIAG);
  EXPECT_EQ(tam_coord_check(out, 1), TAM_COORD_OK);
  const uint8_t unknown[1] = {11};
  EXPECT_EQ(tam_coord_check(unknown, 1), TAM_COORD_UNKNOWN_TYPE);
  EXPECT_EQ(tam_coord_check(unknown, 0), TAM_COORD_EMPTY);
}

TEST(TamCoord, DiagnosticsRoundTripBigEndian) {
  tam_diag_msg_t d{};
  d.version = 1;
  d.reset_cause = 0x08;
  for (uint8_t i = 0; i < TAM_DIAG_COUNTERS; ++i) d.counters[i] = static_cast<uint16_t>(0x0100 * i + i);
  uint8_t out[TAM_DIAG_LEN];
  ASSERT_EQ(tam_coord_pack_diag(out, &d), TAM_DIAG_LEN);
  EXPECT_EQ(out[TAM_DIAG_OFF_COUNTERS + 2 * 3], 0x03);
  EXPECT_EQ(out[TAM_DIAG_OFF_COUNTERS + 2 * 3 + 1], 0x03);
  tam_diag_msg_t v{};
  ASSERT_TRUE(tam_coord_unpack_diag(out, TAM_DIAG_LEN, &v));
  EXPECT_EQ(v.reset_cause, 0x08);
  EXPECT_EQ(v.counters[TAM_DIAG_C_I2C_FAILED], 0x0C0C);
  EXPECT_FALSE(tam_coord_unpack_diag(out, TAM_DIAG_LEN - 1, &v));
  EXPECT_EQ(tam_coord_check(out, TAM_DIAG_LEN), TAM_COORD_OK);
}

TEST(TamCoord, EveryMessageFitsOneReceiveFrame) {
  EXPECT_LE(XB_RX_HEADER_LEN + TAM_COORD_MAX_LEN, XB_MAX_FRAME_DATA);
  EXPECT_LE(XB_TX_HEADER_LEN + TAM_COORD_MAX_LEN, XB_MAX_FRAME_DATA);
}

}  // namespace
