// The range-and-bearing driver against the board model running the real
// firmware logic: what goes on the air, how many bus operations each 20 ms
// tick costs, what the controller receives.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "rab_rig.hpp"

using namespace rig;
namespace hal = tsswarm::hal;

namespace {

constexpr double kPi = std::numbers::pi;

TEST(RabDriver, StartConfiguresTheBoard) {
  i2c::RabDriverConfig cfg;
  cfg.tx_power = 42;
  RabRig r(cfg);
  r.start();
  EXPECT_EQ(r.board.data_bits(), 32u);
  EXPECT_EQ(r.board.tx_power(), 42u);
  EXPECT_EQ(r.board.bad_access(), 0u) << "the driver only writes registers the firmware accepts";
  EXPECT_FALSE(r.drv->degraded());
}

TEST(RabDriver, PayloadWordMapping) {
  EXPECT_EQ(i2c::RabDriver::word_from_payload({0x11, 0x22, 0x33, 0x44}), 0x44332211u);
  EXPECT_EQ(i2c::RabDriver::payload_from_word(0x44332211u), (hal::RabPayload{0x11, 0x22, 0x33, 0x44}));
}

TEST(RabDriver, NothingIsSentBeforeAct) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(1, 2, 3, 4));
  EXPECT_EQ(r.emit_tick(), 0u);
  EXPECT_TRUE(r.air().empty());
}

TEST(RabDriver, SendAllIsOneBusOperationPerTickInSteadyState) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(0x11, 0x22, 0x33, 0x44));
  r.drv->act();
  EXPECT_EQ(r.emit_tick(), 3u) << "first tick: aux load (13; 19+20) and send (14)";
  auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0x44332211u);
  EXPECT_EQ(e[0].emitters, 0x0FFFu);
  // 50 ticks = 1 s of 20 ms periods: one transaction each, one frame each.
  int frames = 0;
  for (int t = 0; t < 50; ++t) {
    ASSERT_EQ(r.emit_tick(), 1u) << "tick " << t;
    for (const auto& f : r.air()) {
      EXPECT_EQ(f.data, 0x44332211u);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 50);
  const auto log = r.bus.log();
  EXPECT_EQ(log.back().tx, (std::vector<std::uint8_t>{RAB_REG_SEND_ALL, 0x11}));
  EXPECT_EQ(r.drv->stats().sends, 51u);
}

TEST(RabDriver, ChangingOnlyTheFirstByteCostsOneOperation) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(1, 0xAA, 0xBB, 0xCC));
  r.drv->act();
  r.emit_tick();
  r.drv->send_all(pl(2, 0xAA, 0xBB, 0xCC));
  r.drv->act();
  EXPECT_EQ(r.emit_tick(), 1u) << "aux (bytes 1..3) unchanged: only register 14";
  r.air();
  r.emit_tick();
  const auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 0xCCBBAA02u);
}

TEST(RabDriver, OneTransmissionQueuedPerRequestNoOverflow) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(9, 9, 9, 9));
  r.drv->act();
  // Ticks faster than the air drains (no slots between): the board keeps one
  // pending frame, never a backlog.
  for (int t = 0; t < 10; ++t) r.emit_tick();
  EXPECT_EQ(r.air(1000).size(), 1u);
}

TEST(RabDriver, PerEmitterDataLikeTheController) {
  RabRig r;
  r.start();
  const auto all = pl(7, 1, 2, 3);
  const auto dir = pl(8, 1, 2, 3);
  for (int e = 0; e < hal::kRabEmitterCount; ++e) r.drv->send_on(e, e == 4 ? dir : all);
  r.drv->act();
  // Forget old stores (3), aux (2), the 12 stores in one run (all share
  // bytes 1..3), send stored (1).
  EXPECT_EQ(r.emit_tick(), 7u);
  std::set<std::uint32_t> seen;
  std::uint16_t dir_mask = 0;
  for (const auto& f : r.air()) {
    seen.insert(f.data);
    if (f.data == i2c::RabDriver::word_from_payload(dir)) dir_mask = f.emitters;
  }
  EXPECT_EQ(seen, (std::set<std::uint32_t>{0x03020107u, 0x03020108u}));
  EXPECT_EQ(dir_mask, 1u << 4);
  for (int t = 0; t < 10; ++t) ASSERT_EQ(r.emit_tick(), 1u) << "steady state: register 15 only";
  EXPECT_EQ(r.bus.log().back().tx, (std::vector<std::uint8_t>{RAB_REG_SEND_STORED, 0}));
  EXPECT_EQ(r.board.bad_access(), 0u);
  // The odd emitter moves from 4 to 5: one store run (4, 5) and the send.
  r.air();
  for (int e = 0; e < hal::kRabEmitterCount; ++e) r.drv->send_on(e, e == 5 ? dir : all);
  r.drv->act();
  EXPECT_EQ(r.emit_tick(), 2u);
  bool saw_dir = false;
  for (const auto& f : r.air()) {
    if (f.data == i2c::RabDriver::word_from_payload(dir)) {
      saw_dir = true;
      EXPECT_EQ(f.emitters, 1u << 5);
    } else {
      EXPECT_EQ(f.data, i2c::RabDriver::word_from_payload(all));
    }
  }
  EXPECT_TRUE(saw_dir);
}

TEST(RabDriver, PerEmitterAllSameIsSentAsOneAllEmitterOperation) {
  RabRig r;
  r.start();
  for (int e = 0; e < hal::kRabEmitterCount; ++e) r.drv->send_on(e, pl(5, 5, 5, 5));
  r.drv->act();
  r.emit_tick();
  EXPECT_EQ(r.bus.log().back().tx[0], RAB_REG_SEND_ALL);
}

TEST(RabDriver, ShrinkingTheEmitterSetSilencesTheOthers) {
  RabRig r;
  r.start();
  r.drv->send_on(2, pl(1, 0, 0, 0));
  r.drv->send_on(3, pl(1, 0, 0, 0));
  r.drv->act();
  r.emit_tick();
  auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].emitters, (1u << 2) | (1u << 3));
  r.drv->send_on(9, pl(2, 0, 0, 0));  // a new step: only emitter 9
  r.drv->act();
  r.emit_tick();
  e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].data, 2u);
  EXPECT_EQ(e[0].emitters, 1u << 9) << "emitters 2 and 3 must not send their old data";
  r.emit_tick();
  e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].emitters, 1u << 9);
  EXPECT_EQ(r.board.data_bits(), 32u);
}

TEST(RabDriver, SendOnCombinesWithinAStepAndCountsBadIndices) {
  RabRig r;
  r.start();
  r.drv->send_on(1, pl(3, 0, 0, 0));
  r.drv->send_on(2, pl(3, 0, 0, 0));
  r.drv->send_on(12, pl(3, 0, 0, 0));
  r.drv->send_on(-1, pl(3, 0, 0, 0));
  r.drv->act();
  r.emit_tick();
  auto e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].emitters, 0b110u);
  EXPECT_EQ(r.drv->stats().bad_emitter_index, 2u);
  // No RAB call in the next step: the message stays.
  r.drv->act();
  r.emit_tick();
  e = r.air();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].emitters, 0b110u);
}

TEST(RabDriver, SilenceStopsEmitting) {
  RabRig r;
  r.start();
  r.drv->send_all(pl(1, 1, 1, 1));
  r.drv->act();
  r.emit_tick();
  EXPECT_EQ(r.air().size(), 1u);
  r.drv->silence();
  r.drv->act();
  for (int t = 0; t < 5; ++t) EXPECT_EQ(r.emit_tick(), 0u);
  EXPECT_TRUE(r.air().empty());
}

TEST(RabDriver, ReceivedPacketsAppearAtTheNextSense) {
  RabRig r;
  r.start();
  r.board.deliver(0x04030201u, -15708, 500, 900, 8);  // bearing -pi/2: sign extension
  r.board.deliver(0x0000FFFFu, 7854, 3000, 900, 1);
  EXPECT_EQ(r.poll_tick(), 3u) << "status block, then one 12-byte block per waiting message";
  EXPECT_TRUE(r.drv->packets().empty()) << "nothing before sense()";
  r.drv->sense();
  const auto p = r.drv->packets();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].data, (hal::RabPayload{1, 2, 3, 4}));
  EXPECT_NEAR(p[0].bearing_rad, -kPi / 2, 1e-4);
  EXPECT_NEAR(p[0].range_cm, i2c::kRabDefaultK * std::exp(i2c::kRabRangeA + i2c::kRabRangeB * 500), 1e-9);
  EXPECT_EQ(p[1].data, (hal::RabPayload{0xFF, 0xFF, 0, 0}));
  EXPECT_NEAR(p[1].bearing_rad, kPi / 4, 1e-4);
  EXPECT_LT(p[1].range_cm, p[0].range_cm) << "larger raw = closer";
  EXPECT_EQ(r.drv->raw_ranges().size(), 2u);
  EXPECT_EQ(r.drv->raw_ranges()[1], 3000u);
  r.drv->sense();
  EXPECT_TRUE(r.drv->packets().empty()) << "a packet is delivered once";
  EXPECT_EQ(r.poll_tick(), 1u) << "an empty poll is one transaction";
}

TEST(RabDriver, CalibrationFactorScalesTheRange) {
  i2c::RabDriverConfig cfg;
  cfg.range_k = 2 * i2c::kRabDefaultK;
  RabRig r(cfg);
  r.start();
  r.board.deliver(1, 0, 1000);
  r.poll_tick();
  r.drv->sense();
  ASSERT_EQ(r.drv->packets().size(), 1u);
  EXPECT_NEAR(r.drv->packets()[0].range_cm, 2 * i2c::rab_range_cm(i2c::kRabDefaultK, 1000), 1e-9);
  EXPECT_THROW(i2c::RabDriver(r.bus, i2c::RabDriverConfig{.range_k = 0.0}), std::invalid_argument);
}

TEST(RabDriver, BearingIsInMinusPiToPi) {
  RabRig r;
  r.start();
  r.board.deliver(1, -31416, 100);
  r.board.deliver(2, 31416, 100);
  r.board.deliver(3, -1, 100);
  r.poll_tick();
  r.drv->sense();
  ASSERT_EQ(r.drv->packets().size(), 3u);
  for (const auto& p : r.drv->packets()) {
    EXPECT_GT(p.bearing_rad, -kPi);
    EXPECT_LE(p.bearing_rad, kPi);
  }
  EXPECT_NEAR(std::abs(r.drv->packets()[0].bearing_rad), kPi, 1e-4);
  EXPECT_NEAR(r.drv->packets()[2].bearing_rad, -1e-4, 1e-9);
}

TEST(RabDriver, FullBoardFifoIsReportedAndDrained) {
  RabRig r;
  r.start();
  for (std::uint32_t i = 0; i < 12; ++i) r.board.deliver(i, 0, 100);
  r.poll_tick();
  r.drv->sense();
  EXPECT_EQ(r.drv->packets().size(), 10u);
  EXPECT_EQ(r.drv->stats().board_lost, 2u);
  EXPECT_EQ(r.drv->packets()[9].data[0], 9u);
}

TEST(RabDriver, ImpossibleBlocksAreDiscarded) {
  RabRig r;
  r.start();
  r.board.deliver(1, 0, 100, 900, 12);  // receiver 12 does not exist
  r.board.deliver(2, 0, 5000);          // raw range above 4096
  r.board.deliver(3, 0, 100, 900, 3);
  r.poll_tick();
  r.drv->sense();
  ASSERT_EQ(r.drv->packets().size(), 1u);
  EXPECT_EQ(r.drv->packets()[0].data[0], 3u);
  EXPECT_EQ(r.drv->stats().rejected_blocks, 2u);
}

TEST(RabDriver, ControllerBufferIsBounded) {
  i2c::RabDriverConfig cfg;
  cfg.max_buffered_packets = 15;
  RabRig r(cfg);
  r.start();
  for (int round = 0; round < 2; ++round) {
    for (std::uint32_t i = 0; i < 10; ++i) r.board.deliver(i, 0, 100);
    r.poll_tick();
  }
  r.drv->sense();
  EXPECT_EQ(r.drv->packets().size(), 15u);
  EXPECT_EQ(r.drv->stats().dropped_packets, 5u);
}

TEST(RabDriver, RealThreadsStartAndStopCleanly) {
  // Real tickers (1 ms periods) and the controller stepping concurrently: no
  // assertion on durations, only on what happened and that stop() joins.
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  bus.attach(RAB_I2C_ADDRESS, board);
  i2c::RabDriverConfig cfg;
  cfg.emit_period = std::chrono::milliseconds(1);
  cfg.poll_period = std::chrono::milliseconds(1);
  i2c::RabDriver drv(bus, cfg);
  ASSERT_TRUE(drv.start().ok());
  drv.send_all(pl(1, 2, 3, 4));
  drv.act();
  std::size_t got = 0;
  for (int i = 0; i < 5000 && (drv.stats().sends < 5 || got < 3); ++i) {
    board.deliver(0x10, 0, 100);
    board.run_slots(10);
    drv.sense();
    got += drv.packets().size();
    drv.act();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  drv.stop();
  EXPECT_GE(drv.stats().sends, 5u);
  EXPECT_GE(got, 3u);
  const auto after = bus.transfers();
  drv.stop();  // idempotent
  board.run_slots(100);
  EXPECT_EQ(bus.transfers(), after) << "no bus traffic after stop()";
  EXPECT_FALSE(drv.degraded());
}

}  // namespace
