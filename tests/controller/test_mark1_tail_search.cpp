// The tail's search for the next guardian (controller/src/mark1_tail_sweep.cpp)
// and the link's motion options, driven with scripted sensor input: the
// thesis's sweep, the stalled-sweep reversal, the probe that tells a wall from
// open space, link numbers past 31, the alignment and spacing hysteresis, and
// the moves towards a neighbour heard but out of the camera's sight.
#include <gtest/gtest.h>

#include <cmath>

#include "mark1_rig.hpp"

using namespace tsswarm::testing::mark1_rig;  // NOLINT(google-build-using-namespace): the rig of every test here

namespace {

// The tail (link 1 of branch 0) sweeping: no join for tail_join_timeout_s.
// World frame: the tail at the origin, first heading along +x, its
// predecessor (the guardian) fixed at (0, -15 cm). The tail is wedged: it
// turns on the spot as commanded but cannot move, so the guardian's bearing
// turns against the robot's own rotation. step() returns where the commanded
// motion points round the guardian: +1 anticlockwise (world direction pi:
// the guardian -> tail direction is +pi/2), -1 clockwise, 0 paused or only
// turning on the spot.
double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

struct WedgedTail {
  Rig& g;
  double heading = 0;  // rad, world, integrated from the commanded wheels
  int step() {
    g.step_with({}, {{Colour::cyan, 15.0, wrap(-kPi / 2 - heading)}});
    const auto w = g.r.wheels.s;
    heading += (w.right_cm_s - w.left_cm_s) / tsswarm::hal::kAxleLengthCm * 0.1;
    const double fwd = 0.5 * (w.left_cm_s + w.right_cm_s);
    if (fwd == 0.0) return 0;
    const double dir = fwd > 0 ? heading : heading + kPi;
    return std::cos(dir - kPi) > 0 ? 1 : -1;
  }
};

// What a tail that stays where it is (its guardian 15 cm straight behind it)
// commands in each of `steps` steps, counted by kind.
struct Commands {
  int out = 0;    // straight ahead: away from the predecessor
  int back = 0;   // straight back: towards it
  int turn = 0;   // turning on the spot (the start of a sweep move)
  int still = 0;  // nothing
  int first_turn = -1;
  double first_turn_sign = 0;  // > 0: to the left
};

Commands watch_tail(Rig& g, int steps, const std::vector<RabPacket>& heard = {}) {
  Commands c;
  for (int i = 0; i < steps; ++i) {
    g.step_with(heard, {{Colour::cyan, 15.0, kPi}});
    const double f = forward(g), t = turning(g);
    if (std::abs(t) > 1e-6) {
      ++c.turn;
      if (c.first_turn < 0) {
        c.first_turn = i;
        c.first_turn_sign = t;
      }
    } else if (f > 1e-6) {
      ++c.out;
    } else if (f < -1e-6) {
      ++c.back;
    } else {
      ++c.still;
    }
  }
  return c;
}

}  // namespace

// Thesis §3.5, proposed fix 3: a sweep that makes no headway reverses.
TEST(Mark1Tail, SweepWithoutHeadwayReverses) {
  for (const bool reverse : {true, false}) {
    SCOPED_TRACE(reverse ? "tail_sweep_reverse" : "thesis: always anticlockwise");
    tsswarm::controller::Mark1Params params;
    params.tail_sweep_reverse = reverse;
    Rig g(params);
    join_as_tail(g);
    ASSERT_EQ(g.c.role(), Role::tail);
    WedgedTail t{g};
    int ccw = 0, cw = 0, first_cw = -1;
    for (int i = 0; i < 600; ++i) {
      const int d = t.step();
      if (d == 1) ++ccw;
      if (d == -1) {
        ++cw;
        if (first_cw < 0) first_cw = i;
      }
    }
    ASSERT_GT(ccw, 0) << "the tail never swept anticlockwise";
    if (reverse) {
      EXPECT_GT(cw, 0) << "the sweep kept pushing without headway";
      // Not before two whole stalled move phases after the join timeout.
      EXPECT_GT(first_cw, 150 + 40);
    } else {
      EXPECT_EQ(cw, 0);
    }
  }
}

// The thesis's rule: nobody joined for tail_join_timeout_s means "blocked";
// the tail starts to sweep (its first command is a turn, the perpendicular
// move) right after the timeout.
TEST(Mark1Tail, WithoutProbeTheTimeoutStartsTheSweep) {
  Rig g;  // tail_probe_cm = 0
  join_as_tail(g);
  const Commands c = watch_tail(g, 200);
  EXPECT_EQ(c.out, 0);
  // 15 s = 150 steps after it became tail, then the next move phase of the
  // 2 s move / 2 s pause cycle that started when it became tail.
  EXPECT_GE(c.first_turn, 145);
  EXPECT_LE(c.first_turn, 172);
}

// With tail_probe_cm the tail first drives out along the branch; nothing in
// the way, it goes back and waits for runners: no sweep in open space.
TEST(Mark1Tail, ProbeInOpenSpaceWaitsInsteadOfSweeping) {
  tsswarm::controller::Mark1Params p;
  p.tail_probe_cm = 10;
  Rig g(p);
  join_as_tail(g);
  const Commands first = watch_tail(g, 150 + 40);  // the timeout, then the probe (10 cm at 3 cm/s)
  EXPECT_EQ(first.turn, 0);
  EXPECT_GE(first.out, 30);
  EXPECT_LE(first.out, 35);
  const Commands after = watch_tail(g, 110);  // less than another timeout: waits
  EXPECT_EQ(after.turn + after.out + after.back, 0);
  const Commands again = watch_tail(g, 80);  // then probes again
  EXPECT_GE(again.out, 30);
  EXPECT_EQ(again.turn, 0);
}

// A probe that meets a wall (the front proximity sensors) turns into the
// sweep, anticlockwise; after tail_probe_every_s of sweeping it probes again.
TEST(Mark1Tail, ProbeThatMeetsAWallSweeps) {
  tsswarm::controller::Mark1Params p;
  p.tail_probe_cm = 10;
  Rig g(p);
  join_as_tail(g);
  g.r.proximity.values[0] = g.r.proximity.values[7] = 0.3;  // the two front sensors
  const Commands c = watch_tail(g, 150 + 30);
  EXPECT_LE(c.out, 2);  // the wall is met at once
  ASSERT_GE(c.first_turn, 145);
  EXPECT_LE(c.first_turn, 155);
  EXPECT_GT(c.first_turn_sign, 0.0);  // to the left: anticlockwise round the guardian
  g.r.proximity.values = {};  // the sweep has cleared the wall
  const Commands sweep_on = watch_tail(g, 240);
  EXPECT_GT(sweep_on.turn, 0);  // it sweeps for tail_probe_every_s (20 s) before probing again
  EXPECT_GT(sweep_on.out, 25);  // ... and then probes
}

// A tail that hears a guardian not yet in the chain sweeps without probing:
// that guardian is within RAB range, and the sweep may well reach it.
TEST(Mark1Tail, HeardGuardianSkipsTheProbe) {
  tsswarm::controller::Mark1Params p;
  p.tail_probe_cm = 10;
  Rig g(p);
  join_as_tail(g);
  const auto far_guardian = packet(g_adv(9, 1, false, Colour::blue, /*chain=*/false), 60, 0.5);
  const Commands c = watch_tail(g, 170, {far_guardian});
  EXPECT_EQ(c.out, 0);
  EXPECT_GE(c.first_turn, 145);
  p.tail_probe_unless_guardian = false;
  Rig h(p);
  join_as_tail(h);
  const Commands d = watch_tail(h, 170, {far_guardian});
  EXPECT_GT(d.out, 0);
}

// Link numbers are 5 bits: the runner that joins link 31 becomes link 1 of
// the same branch, and steps up when link 31 (not a guardian) steps down.
TEST(Mark1Tail, LinkNumbersWrapAfter31) {
  Rig g;
  m1::Message tdir;
  tdir.id = 77;
  tdir.brn = 1;
  tdir.link_no = 31;
  tdir.tail = true;
  tdir.dir_feed = true;
  const Blob old_tail{Colour::magenta, 15.0, kPi};
  g.step_with({packet(tdir, 15, kPi)}, {old_tail});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::request);
  m1::Message tres = tdir;
  tres.dir_feed = false;
  tres.req_res = true;
  tres.id = 42;
  g.step_with({packet(tres, 15, kPi)}, {old_tail});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::acknowledge);
  m1::Message now_link = tdir;
  now_link.tail = false;
  now_link.dir_feed = false;
  g.step_with({packet(now_link, 15, kPi)}, {{Colour::yellow, 15.0, kPi}});
  ASSERT_EQ(g.c.role(), Role::tail);
  EXPECT_EQ(g.c.link_number(), 1);
  EXPECT_EQ(g.c.branch(), 1);
}

// Alignment: beyond link_alignment_tolerance_deg the link corrects; with
// link_alignment_stop_deg it goes on correcting down to that bend, where the
// thesis's rule (no stop value) stops at the tolerance.
TEST(Mark1Link, AlignmentHysteresis) {
  for (const double stop : {10.0, 2.0}) {
    SCOPED_TRACE(stop);
    tsswarm::controller::Mark1Params p;
    p.link_alignment_stop_deg = stop;
    Rig g(p);
    make_link(g);
    const double d12 = 12.0 * kPi / 180.0, d6 = 6.0 * kPi / 180.0, d1 = 1.0 * kPi / 180.0;
    // Neighbours 15 cm away (no distance correction), bent by 12, then 6, then 1 degree.
    g.step_with({}, {{Colour::yellow, 15.0, d12}, {Colour::cyan, 15.0, kPi}});
    EXPECT_NE(turning(g), 0.0);
    g.step_with({}, {{Colour::yellow, 15.0, d6}, {Colour::cyan, 15.0, kPi}});
    if (stop < 6.0) {
      EXPECT_NE(turning(g), 0.0) << "stopped aligning before the stop value";
    } else {
      EXPECT_EQ(turning(g), 0.0);
      EXPECT_EQ(forward(g), 0.0);
    }
    g.step_with({}, {{Colour::yellow, 15.0, d1}, {Colour::cyan, 15.0, kPi}});
    EXPECT_EQ(turning(g), 0.0);
    EXPECT_EQ(forward(g), 0.0);
    g.step_with({}, {{Colour::yellow, 15.0, d6}, {Colour::cyan, 15.0, kPi}});  // inside the tolerance again
    EXPECT_EQ(turning(g), 0.0);
  }
}

// link_reach_unseen_s: an established link whose own successor the RAB hears
// but the camera does not place (a gap wider than its 33.5 cm) moves towards
// it along the RAB bearing, after that long; off, it stays frozen.
TEST(Mark1Link, ReachesAHeardButUnseenNeighbour) {
  for (const double after_s : {0.0, 2.0}) {
    SCOPED_TRACE(after_s);
    tsswarm::controller::Mark1Params p;
    p.link_reach_unseen_s = after_s;
    Rig g(p);
    make_link(g);  // link 1 of branch 0 behind guardian 5
    const m1::Message next = chain_member(50, 2, false, true);  // link 2, established, 50 cm to the left, not seen
    m1::Message guardian = g_adv(5, 0, true, Colour::red);
    const std::vector<RabPacket> heard{packet(next, 50, kPi / 2), packet(guardian, 15, kPi)};
    const std::vector<Blob> seen{{Colour::cyan, 15.0, kPi}};
    int moved_before = 0, left_after = 0;
    for (int i = 0; i < 40; ++i) {
      g.step_with(heard, seen);
      ASSERT_TRUE(g.c.established());
      const bool moving = std::abs(turning(g)) > 1e-6 || std::abs(forward(g)) > 1e-6;
      if (i < 18 && moving) ++moved_before;
      if (i >= 22 && turning(g) > 1e-6) ++left_after;
    }
    EXPECT_EQ(moved_before, 0);
    if (after_s > 0) {
      EXPECT_EQ(left_after, 18);
    } else {
      EXPECT_EQ(left_after, 0);
    }
  }
}

// link_keep_predecessor_s: a link of a branch under construction whose own
// predecessor the RAB hears but the camera does not place (the branch has
// torn) turns back towards it along the RAB bearing after that long, even
// though the successor it does see is at the right spacing; off, it stays.
TEST(Mark1Link, GoesBackToAHeardButUnseenPredecessor) {
  for (const double after_s : {0.0, 2.0}) {
    SCOPED_TRACE(after_s);
    tsswarm::controller::Mark1Params p;
    p.link_keep_predecessor_s = after_s;
    Rig g(p);
    make_link(g);  // link 1 of branch 0 behind guardian 5
    const m1::Message tail = chain_member(50, 2, true);  // link 2, the tail, 15 cm ahead and seen
    m1::Message guardian = g_adv(5, 0, true, Colour::red);  // 50 cm to the left, not seen
    const std::vector<RabPacket> heard{packet(tail, 15, 0.0), packet(guardian, 50, kPi / 2)};
    const std::vector<Blob> seen{{Colour::magenta, 15.0, 0.0}};
    int moved_before = 0, left_after = 0;
    for (int i = 0; i < 40; ++i) {
      g.step_with(heard, seen);
      ASSERT_FALSE(g.c.established());
      const bool moving = std::abs(turning(g)) > 1e-6 || std::abs(forward(g)) > 1e-6;
      if (i < 18 && moving) ++moved_before;
      if (i >= 22 && turning(g) > 1e-6) ++left_after;
    }
    EXPECT_EQ(moved_before, 0);
    EXPECT_EQ(left_after, after_s > 0 ? 18 : 0);
    // Seen again: the ordinary link rules apply at once (the tail in place: still).
    g.step_with({packet(tail, 15, 0.0), packet(guardian, 15, kPi)},
                {{Colour::magenta, 15.0, 0.0}, {Colour::cyan, 15.0, kPi}});
    EXPECT_EQ(turning(g), 0.0);
    EXPECT_EQ(forward(g), 0.0);
  }
}

// The same for the tail: it goes back to its predecessor and offers no T_DIR
// meanwhile, so that no runner extends a torn-off piece of branch.
TEST(Mark1Tail, GoesBackToAHeardButUnseenPredecessorAndOffersNothing) {
  for (const double after_s : {0.0, 2.0}) {
    SCOPED_TRACE(after_s);
    tsswarm::controller::Mark1Params p;
    p.link_keep_predecessor_s = after_s;
    Rig g(p);
    join_as_tail(g);  // link 1 of branch 0 behind guardian 5
    const m1::Message guardian = g_adv(5, 0, true, Colour::red);
    const auto offers_t_dir = [&] {
      for (int e = 0; e < 12; ++e)
        if (const auto m = g.sent(e); m && m->tail && m->dir_feed) return true;
      return false;
    };
    int left_after = 0, offers_after = 0;
    for (int i = 0; i < 40; ++i) {
      g.step_with({packet(guardian, 50, kPi / 2)});
      ASSERT_EQ(g.c.role(), Role::tail);
      if (i >= 22) {
        if (turning(g) > 1e-6) ++left_after;
        if (offers_t_dir()) ++offers_after;
      }
    }
    EXPECT_EQ(left_after, after_s > 0 ? 18 : 0);
    EXPECT_EQ(offers_after, after_s > 0 ? 0 : 18);
  }
}

// link_spacing_stop_cm: a link of a branch under construction that finds a
// neighbour too close goes on correcting until it is that close to the
// target, or halfway between two neighbours that are both too close;
// without it (stop = the tolerance) it stops at the tolerance's edge.
TEST(Mark1Link, SpacingHysteresisGoesOnToTheTargetOrHalfway) {
  for (const double stop_cm : {5.0, 1.5}) {
    SCOPED_TRACE(stop_cm);
    tsswarm::controller::Mark1Params p;
    p.link_spacing_stop_cm = stop_cm;
    Rig g(p);
    make_link(g);  // link 1 of branch 0: guardian 5 behind, tail (link 2) ahead
    const m1::Message tail = chain_member(50, 2, true);
    const m1::Message guardian = g_adv(5, 0, true, Colour::red);
    const auto at = [&](double pred_cm, double succ_cm) {
      g.step_with({packet(guardian, pred_cm, kPi), packet(tail, succ_cm, 0.0)},
                  {{Colour::cyan, pred_cm, kPi}, {Colour::magenta, succ_cm, 0.0}});
      EXPECT_TRUE(g.c.role() == Role::link && !g.c.established());
      return forward(g);
    };
    EXPECT_GT(at(9.0, 15.0), 0.0);  // too close to the guardian: away from it, towards the tail
    if (stop_cm < 5.0) {
      EXPECT_GT(at(11.0, 14.0), 0.0);   // inside the tolerance, but not yet within 1.5 cm
      EXPECT_EQ(at(12.5, 12.0), 0.0);   // halfway between two close neighbours: done
      EXPECT_EQ(at(12.0, 15.0), 0.0);   // and it stays done inside the tolerance
      EXPECT_GT(at(9.0, 15.0), 0.0);    // out of it again: corrects again ...
      EXPECT_GT(at(13.0, 17.0), 0.0);   // ... on past the tolerance's edge ...
      EXPECT_EQ(at(14.0, 16.0), 0.0);   // ... until within 1.5 cm of 15
      EXPECT_LT(at(22.0, 15.0), 0.0);   // too far from the guardian: back towards it (the thesis's rule) ...
      EXPECT_EQ(at(19.0, 15.0), 0.0);   // ... which only a compressed gap carries on past the tolerance's edge
    } else {
      EXPECT_EQ(at(11.0, 14.0), 0.0);  // inside the tolerance: nothing to correct
      EXPECT_EQ(at(12.5, 12.0), 0.0);
    }
  }
}
