#pragma once
// A range-and-bearing driver on a fake bus holding the board model (real
// firmware logic), paced by manual tickers: tests count bus operations per
// tick, never wall-clock time.
#include <gtest/gtest.h>

#include <memory>

#include "tsswarm/runtime/i2c/device_models.hpp"
#include "tsswarm/runtime/i2c/rab_driver.hpp"

namespace rig {

namespace i2c = tsswarm::runtime::i2c;

struct RabRig {
  i2c::FakeI2cBus bus;
  i2c::RabBoardModel board;
  i2c::ManualTicker* emit = nullptr;
  i2c::ManualTicker* poll = nullptr;
  std::unique_ptr<i2c::RabDriver> drv;

  explicit RabRig(i2c::RabDriverConfig cfg = {}) {
    bus.attach(RAB_I2C_ADDRESS, board);
    auto e = std::make_unique<i2c::ManualTicker>();
    auto p = std::make_unique<i2c::ManualTicker>();
    emit = e.get();
    poll = p.get();
    drv = std::make_unique<i2c::RabDriver>(bus, cfg, std::move(e), std::move(p));
  }
  void start() { ASSERT_TRUE(drv->start().ok()); }
  // One emitter tick; returns the number of bus transfers it made.
  std::uint64_t emit_tick() {
    const auto before = bus.transfers();
    EXPECT_TRUE(emit->run(1));
    return bus.transfers() - before;
  }
  std::uint64_t poll_tick() {
    const auto before = bus.transfers();
    EXPECT_TRUE(poll->run(1));
    return bus.transfers() - before;
  }
  // Air time: runs the board's slots; returns the frames its emitters sent.
  std::vector<i2c::RabBoardModel::Emitted> air(int slots = 200) {
    board.run_slots(slots);
    return board.take_emitted();
  }
};

inline tsswarm::hal::RabPayload pl(std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
  return {a, b, c, d};
}

}  // namespace rig

#include <cmath>

extern "C" {
#include "rab_geom.h"
}

namespace rig {

// Two robots over the air: what A's emitters send reaches B's receivers with
// peaks from a sender at `bearing_rad` (B's frame): peak_i = level *
// cos(bearing - receiver angle i) where positive, else dark. B's firmware
// decodes the frames and computes bearing and raw range itself.
struct AirLink {
  RabRig& a;
  RabRig& b;
  double bearing_rad = 0.0;
  double level = 2000.0;

  std::array<std::uint16_t, 12> peaks() const {
    std::array<std::uint16_t, 12> p{};
    for (std::size_t i = 0; i < 12; ++i) {
      const double c = std::cos(bearing_rad - rab_geom_receiver_e4[i] * 1e-4);
      p[i] = c > 0.1 ? static_cast<std::uint16_t>(level * c) : 0;
    }
    return p;
  }
  // One 20 ms period: A's emitter tick, 200 slots of air, B polls twice.
  void period() {
    a.emit_tick();
    a.board.run_slots(200);
    const auto lit = peaks();
    static const std::array<std::uint16_t, 12> dark{};
    for (std::uint16_t m : a.board.take_slot_masks()) b.board.run_slots(1, m != 0 ? &lit : &dark);
    (void)a.board.take_emitted();
    b.poll_tick();
  }
};

}  // namespace rig
