// The register models: the RAB board runs the real firmware logic (checked
// against the protocol's golden transactions), the ground sensor and the RGB
// LEDs follow platform.md's register maps.
#include <gtest/gtest.h>

#include "tsswarm/runtime/i2c/device_models.hpp"

extern "C" {
#include "tsswarm/protocol/rab_golden.h"
}

namespace i2c = tsswarm::runtime::i2c;
using i2c::I2cErrc;

namespace {

TEST(RabBoardModel, BootStatusBlockIsTheGoldenOne) {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  bus.attach(RAB_I2C_ADDRESS, board);
  std::array<std::uint8_t, RAB_I2C_STATUS_LEN> s{};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, RAB_I2C_ADDRESS, RAB_REG_STATUS, s).ok());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i], rab_golden_status_boot[i]) << "register 0x3" << i;
}

TEST(RabBoardModel, MessageBlockReadIsTheGoldenOne) {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  bus.attach(RAB_I2C_ADDRESS, board);
  board.deliver(RAB_GOLDEN_READ_MSG_DATA, RAB_GOLDEN_READ_MSG_BEARING, RAB_GOLDEN_READ_MSG_RANGE,
                RAB_GOLDEN_READ_MSG_PEAK, RAB_GOLDEN_READ_MSG_SENSOR);
  EXPECT_EQ(board.fifo_count(), 1u);
  std::array<std::uint8_t, RAB_I2C_MSG_BLOCK_LEN> blk{};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, RAB_I2C_ADDRESS, RAB_REG_POP, blk).ok());
  for (std::size_t i = 0; i < blk.size(); ++i) EXPECT_EQ(blk[i], rab_golden_read_msg_bytes[i]) << "register " << i;
  EXPECT_EQ(board.fifo_count(), 0u);
  // A second pop: nothing.
  ASSERT_TRUE(i2c::i2c_read_regs(bus, RAB_I2C_ADDRESS, RAB_REG_POP, blk).ok());
  EXPECT_EQ(blk[0], 0u);
}

TEST(RabBoardModel, Send32GoesOnTheAirAndIsDecodedByTheFirmwareReceiver) {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  bus.attach(RAB_I2C_ADDRESS, board);
  ASSERT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, RAB_REG_DATA_LENGTH, 32).ok());
  for (const auto& t : rab_golden_send32) ASSERT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, t[1], t[2]).ok());
  EXPECT_TRUE(board.tx_busy());
  board.run_slots(100);  // 10 ms > 7.8 ms frame
  EXPECT_FALSE(board.tx_busy());
  const auto e = board.take_emitted();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x89ABCDEFu);
  EXPECT_EQ(e[0].emitters, 0x0FFFu);
}

TEST(RabBoardModel, RefusedRegisterIsAckedLikeTheDspicButCounted) {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;  // hardware ACK, like the real board
  bus.attach(RAB_I2C_ADDRESS, board);
  EXPECT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, 18, 1).ok());
  EXPECT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, RAB_REG_DATA_LENGTH, 12).ok());
  EXPECT_EQ(board.bad_access(), 2u);
  EXPECT_EQ(board.data_bits(), 16u);

  i2c::FakeI2cBus bus2;
  i2c::RabBoardModel strict(false);
  bus2.attach(RAB_I2C_ADDRESS, strict);
  const auto r = i2c::i2c_write_reg(bus2, RAB_I2C_ADDRESS, 18, 1);
  EXPECT_EQ(r.code, I2cErrc::nack);
  EXPECT_NE(r.message().find("refused by the firmware"), std::string::npos) << r.message();
}

TEST(RabBoardModel, ResetReturnsToBootConfiguration) {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  bus.attach(RAB_I2C_ADDRESS, board);
  ASSERT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, RAB_REG_DATA_LENGTH, 32).ok());
  ASSERT_TRUE(i2c::i2c_write_reg(bus, RAB_I2C_ADDRESS, RAB_REG_TX_POWER, 7).ok());
  EXPECT_EQ(board.data_bits(), 32u);
  EXPECT_EQ(board.tx_power(), 7u);
  board.reset();
  EXPECT_EQ(board.data_bits(), 16u);
  EXPECT_EQ(board.tx_power(), 100u);
}

TEST(GroundSensorModel, ThreeBigEndianValues) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel g;
  bus.attach(i2c::kGroundSensorAddress, g);
  g.set_raw({0x0102, 0x0304, 0xFFEE});
  std::array<std::uint8_t, 6> b{};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, 0x60, 0, b).ok());
  EXPECT_EQ(b, (std::array<std::uint8_t, 6>{1, 2, 3, 4, 0xFF, 0xEE}));
  std::array<std::uint8_t, 2> c{};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, 0x60, 2, c).ok());
  EXPECT_EQ(c, (std::array<std::uint8_t, 2>{3, 4}));
  EXPECT_EQ(i2c::i2c_read_regs(bus, 0x60, 6, c).code, I2cErrc::nack);
  EXPECT_EQ(g.reads(), 2u);
}

TEST(RgbLedModel, NineByteWriteLed2First) {
  i2c::FakeI2cBus bus;
  i2c::RgbLedModel m;
  bus.attach(i2c::kRgbLedAddress, m);
  const std::array<std::uint8_t, 9> w{1, 2, 3, 4, 5, 6, 7, 8, 9};
  ASSERT_TRUE(i2c::i2c_write(bus, 0x61, w).ok());
  const auto leds = m.leds();
  EXPECT_EQ(leds[2], (std::array<std::uint8_t, 3>{1, 2, 3}));
  EXPECT_EQ(leds[1], (std::array<std::uint8_t, 3>{4, 5, 6}));
  EXPECT_EQ(leds[0], (std::array<std::uint8_t, 3>{7, 8, 9}));
  const std::array<std::uint8_t, 3> shortw{1, 2, 3};
  EXPECT_EQ(i2c::i2c_write(bus, 0x61, shortw).code, I2cErrc::nack);
  EXPECT_EQ(m.refused(), 1u);
  EXPECT_EQ(m.writes(), 1u);
  EXPECT_EQ(m.leds()[2], (std::array<std::uint8_t, 3>{1, 2, 3})) << "a refused write changes nothing";
}

}  // namespace
