// The range-and-bearing driver under I2C faults (NACK, timeout, stuck bus,
// board reset): a clear error and the degraded flag, never wrong data on the
// air or to the controller, and recovery when the board answers again.
#include <gtest/gtest.h>

#include "rab_rig.hpp"

using namespace rig;
using i2c::I2cErrc;

namespace {

// Every frame that went on the air carried one of `allowed`.
void expect_only(const std::vector<i2c::RabBoardModel::Emitted>& frames, std::initializer_list<std::uint32_t> allowed) {
  for (const auto& f : frames) {
    bool ok = false;
    for (auto a : allowed) ok = ok || f.data == a;
    EXPECT_TRUE(ok) << "wrong data on the air: 0x" << std::hex << f.data;
  }
}

TEST(RabFaults, NackOnSendIsReportedThenRecovers) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(1, 2, 3, 4));
  r.drv->act();
  r.emit_tick();
  r.air();
  r.bus.inject_fault(RAB_I2C_ADDRESS, I2cErrc::nack, 1);
  r.emit_tick();
  EXPECT_TRUE(r.drv->degraded());
  const std::string err = r.drv->last_error();
  EXPECT_NE(err.find("range-and-bearing board 0x20 on fake"), std::string::npos) << err;
  EXPECT_NE(err.find("emit"), std::string::npos) << err;
  EXPECT_NE(err.find("nack"), std::string::npos) << err;
  EXPECT_TRUE(r.air().empty());
  r.emit_tick();
  EXPECT_FALSE(r.drv->degraded());
  const auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x04030201u);
  EXPECT_EQ(r.drv->stats().bus_errors, 1u);
}

TEST(RabFaults, FailureInsideTheDataLoadNeverSendsAMixedWord) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(1, 1, 1, 1));
  r.drv->act();
  r.emit_tick();
  r.air();
  for (int skip = 0; skip < 3; ++skip) {  // fail the 1st, 2nd or 3rd transaction of the new word
    const auto next = pl(static_cast<std::uint8_t>(10 + skip), 0x22, 0x33, static_cast<std::uint8_t>(0x40 + skip));
    r.drv->send_all(next);
    r.drv->act();
    r.bus.inject_fault(RAB_I2C_ADDRESS, I2cErrc::timeout, 1, skip);
    r.emit_tick();
    EXPECT_TRUE(r.drv->degraded());
    expect_only(r.air(), {});
    r.emit_tick();
    EXPECT_FALSE(r.drv->degraded());
    const auto e = r.air();
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].data, i2c::RabDriver::word_from_payload(next));
  }
}

TEST(RabFaults, FailureWhileStoringPerEmitterDataNeverSendsStaleOrMixedData) {
  RabRig r;
  r.start();
  for (int skip = 0; skip < 6; ++skip) {
    const auto k = static_cast<std::uint8_t>(skip);
    const auto a = pl(1, k, 0, 0);
    const auto b = pl(2, 9, 9, k);
    r.drv->send_all(pl(3, 3, 3, 3));
    r.drv->act();
    r.emit_tick();
    r.air();
    for (int e = 0; e < 12; ++e) r.drv->send_on(e, e % 2 == 0 ? a : b);
    r.drv->act();
    r.bus.inject_fault(RAB_I2C_ADDRESS, I2cErrc::nack, 1, skip);
    r.emit_tick();
    expect_only(r.air(), {});  // the failed tick sent nothing
    r.poll_tick();             // re-initialises the board if the failure left it half-configured
    r.emit_tick();
    const auto frames = r.air();
    EXPECT_FALSE(frames.empty());
    expect_only(frames, {i2c::RabDriver::word_from_payload(a), i2c::RabDriver::word_from_payload(b)});
    r.bus.clear_faults();
  }
}

TEST(RabFaults, TimeoutOnPollDeliversNothingWrong) {
  RabRig r;
  r.start();
  r.board.deliver(0x11, 100, 200);
  r.board.deliver(0x22, 100, 200);
  r.bus.inject_fault(RAB_I2C_ADDRESS, I2cErrc::timeout, 1, 1);  // the status read works, the 1st block fails
  r.poll_tick();
  EXPECT_TRUE(r.drv->degraded());
  EXPECT_NE(r.drv->last_error().find("poll: message block: timeout"), std::string::npos) << r.drv->last_error();
  r.drv->sense();
  EXPECT_TRUE(r.drv->packets().empty());
  r.poll_tick();
  EXPECT_FALSE(r.drv->degraded());
  r.drv->sense();
  // Both messages are still on the board (the failed read never reached it).
  ASSERT_EQ(r.drv->packets().size(), 2u);
  EXPECT_EQ(r.drv->packets()[0].data[0], 0x11);
}

TEST(RabFaults, StuckBusKeepsTheDriverDegradedUntilItClears) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(5, 6, 7, 8));
  r.drv->act();
  r.bus.inject_bus_fault(I2cErrc::bus_error);
  for (int t = 0; t < 5; ++t) {
    r.emit_tick();
    r.poll_tick();
    EXPECT_TRUE(r.drv->degraded());
  }
  EXPECT_NE(r.drv->last_error().find("bus error"), std::string::npos) << r.drv->last_error();
  EXPECT_TRUE(r.air().empty());
  r.bus.clear_faults();
  r.emit_tick();
  r.poll_tick();
  EXPECT_FALSE(r.drv->degraded());
  const auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x08070605u);
}

TEST(RabFaults, BoardAbsentAtStartIsInitialisedWhenItAppears) {
  RabRig r;
  r.bus.detach(RAB_I2C_ADDRESS);
  const auto res = r.drv->start();
  EXPECT_EQ(res.code, I2cErrc::nack);
  EXPECT_TRUE(r.drv->degraded());
  EXPECT_NE(r.drv->last_error().find("initialisation"), std::string::npos);
  r.drv->send_all(pl(1, 2, 3, 4));
  r.drv->act();
  EXPECT_EQ(r.emit_tick(), 0u) << "never sends to an uninitialised board";
  r.bus.attach(RAB_I2C_ADDRESS, r.board);
  r.poll_tick();
  EXPECT_EQ(r.board.data_bits(), 32u);
  r.emit_tick();
  EXPECT_FALSE(r.drv->degraded());
  const auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x04030201u);
}

TEST(RabFaults, BoardResetIsDetectedAndTheBoardReconfigured) {
  i2c::RabDriverConfig cfg;
  cfg.tx_power = 30;
  RabRig r(cfg);
  r.start();
  r.drv->send_all(pl(1, 2, 3, 4));
  r.drv->act();
  r.emit_tick();
  r.air();
  r.board.reset();  // power glitch: aux, data length and TX power are gone
  r.poll_tick();
  EXPECT_EQ(r.drv->stats().board_resets, 1u);
  EXPECT_EQ(r.board.data_bits(), 32u);
  EXPECT_EQ(r.board.tx_power(), 30u);
  EXPECT_EQ(r.emit_tick(), 3u) << "the data is loaded again";
  const auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x04030201u);
}

}  // namespace
