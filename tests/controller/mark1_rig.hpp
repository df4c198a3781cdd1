// The scripted-input rig of the Mark I protocol-handler tests: one
// controller on fake devices, stepped with given RAB packets, camera blobs
// and TAM bytes; helpers that bring it into a role through its own state
// machine (test_mark1_protocols.cpp, test_mark1_tail_search.cpp).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "fake_devices.hpp"
#include "tsswarm/controller/mark1_controller.hpp"
#include "tsswarm/controller/mark1_message.hpp"

namespace tsswarm::testing::mark1_rig {

namespace m1 = tsswarm::controller::mark1;
using tsswarm::controller::Mark1Controller;
using tsswarm::controller::Role;
using tsswarm::controller::RunnerMode;
using tsswarm::hal::Blob;
using tsswarm::hal::Colour;
using tsswarm::hal::RabPacket;

inline constexpr double kPi = 3.14159265358979323846;

// Mark II controllers (p.variant) speak the Mark II message layout.
struct Rig {
  Rig() = default;
  explicit Rig(const tsswarm::controller::Mark1Params& p)
      : c(r.devices(), p),
        layout(p.variant == tsswarm::controller::Variant::mark2 ? m1::Layout::mark2 : m1::Layout::mark1) {}
  FakeRobot r{42, 7};
  Mark1Controller c{r.devices()};
  m1::Layout layout = m1::Layout::mark1;

  void step() {
    c.step();
    ++r.clock.n;
  }
  // One step with these inputs (cleared afterwards).
  void step_with(std::vector<RabPacket> rab, std::vector<Blob> blobs = {}, std::vector<std::uint8_t> tam = {}) {
    r.rab_rx.pk = std::move(rab);
    r.camera.b = std::move(blobs);
    r.tam.in = std::move(tam);
    step();
    r.rab_rx.pk.clear();
    r.camera.b.clear();
    r.tam.in.clear();
  }
  void idle(int steps) {
    for (int i = 0; i < steps; ++i) step_with({});
  }
  // What the robot sends on emitter e now.
  std::optional<m1::Message> sent(int e = 0) const {
    if (!(r.rab_tx.mask & (1u << e))) return std::nullopt;
    return m1::decode(r.rab_tx.data[static_cast<std::size_t>(e)], layout);
  }
};

inline RabPacket packet(const m1::Message& m, double range_cm, double bearing) { return {m1::encode(m), range_cm, bearing}; }

inline m1::Message g_adv(std::uint8_t id, int cnd, bool conf, Colour task, bool chain = true) {
  m1::Message m;
  m.id = id;
  m.gua = true;
  m.cnd_cnt = static_cast<std::uint8_t>(cnd);
  m.conf = conf;
  m.colour = m1::colour_code(task);
  m.chain = chain;
  return m;
}

// What a member of branch 0 sends: a link, or with `tail` the branch's tail.
inline m1::Message chain_member(std::uint8_t id, std::uint8_t link_no, bool tail, bool est = false) {
  m1::Message m;
  m.id = id;
  m.brn = 0;
  m.link_no = link_no;
  m.tail = tail;
  m.est = est;
  return m;
}

// A runner joins the branch of a guardian-tail (id 5, BRN 0) as its first link.
inline void join_as_tail(Rig& g) {
  m1::Message tdir = g_adv(5, 0, true, Colour::red);
  tdir.tail = true;
  tdir.dir_feed = true;
  const Blob guardian{Colour::cyan, 15.0, kPi};
  g.step_with({packet(tdir, 15, kPi)}, {guardian});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::request);
  ASSERT_TRUE(g.sent(0)->req_res);
  EXPECT_EQ(g.sent(0)->id, 42);
  m1::Message tres = tdir;
  tres.dir_feed = false;
  tres.req_res = true;
  tres.id = 42;
  g.step_with({packet(tres, 15, kPi)}, {guardian});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::acknowledge);
  EXPECT_TRUE(g.sent(0)->tail);  // T_ACK
  EXPECT_EQ(g.c.role(), Role::runner);  // not a tail before the old one steps down
  m1::Message plain = g_adv(5, 0, true, Colour::red);
  g.step_with({packet(plain, 15, kPi)}, {guardian});
  ASSERT_EQ(g.c.role(), Role::tail);
  EXPECT_EQ(g.c.link_number(), 1);
  EXPECT_EQ(g.c.branch(), 0);
}

// Makes a link: joins as tail, then the next tail (LNK_NO 2) appears.
inline void make_link(Rig& g) {
  join_as_tail(g);
  m1::Message next;
  next.id = 50;
  next.tail = true;
  next.brn = 0;
  next.link_no = 2;
  g.step_with({packet(next, 15, 0)}, {{Colour::cyan, 15.0, kPi}, {Colour::magenta, 15.0, 0.0}});
  ASSERT_EQ(g.c.role(), Role::link);
}

inline double forward(const Rig& g) { return 0.5 * (g.r.wheels.s.left_cm_s + g.r.wheels.s.right_cm_s); }
inline double turning(const Rig& g) { return g.r.wheels.s.right_cm_s - g.r.wheels.s.left_cm_s; }

}  // namespace tsswarm::testing::mark1_rig
