// The Mark I protocol handlers driven alone with scripted sensor input: a
// guardian fed G_NTFs, a tail (guardian acting as tail) fed T_REQs from two
// runners at once, a link fed neighbour positions, a runner fed G_ADVs for the
// CND / CONF / CNT cases. The robot is brought into each role through its own
// state machine (performing a task, joining a branch), never by poking state.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>

#include "mark1_rig.hpp"
#include "tsswarm/protocol/tam_robot.h"

using namespace tsswarm::testing::mark1_rig;  // NOLINT(google-build-using-namespace): the rig of every test here

namespace {

// Drives an unattended-task episode: the runner sees a TAM LED ahead, enters,
// hears HELLO, gets `right`, turns round and drives out. Returns the steps it
// took to become a guardian (or -1).
int become_guardian(Rig& g, bool right, Colour task = Colour::green) {
  for (int i = 0; i < 5; ++i) g.step_with({}, {{task, 20.0, 0.0}});
  if (g.c.runner_mode() != RunnerMode::approach) return -1;
  g.step_with({}, {{task, 5.0, 0.0}}, {TAM_ROBOT_HELLO});
  if (g.c.runner_mode() != RunnerMode::in_tam) return -1;
  if (g.r.tam.sent.empty() || g.r.tam.sent.back() != 42) return -1;  // answered with its ID
  g.step_with({}, {{task, 5.0, 0.0}}, {TAM_ROBOT_WORKING});
  g.step_with({}, {{task, 5.0, 0.0}}, {right ? TAM_ROBOT_RIGHT : TAM_ROBOT_WRONG});
  for (int i = 0; i < 600; ++i) {
    if (g.c.role() == Role::guardian) return i;
    g.step_with({}, {});
  }
  return -1;
}

// A runner that performs a task at a guardian (a new one each time: the
// guardian just visited is ignored, as it should be; colour blue) and gets
// `right`; afterwards its CNT has been updated.
void perform_at_guardian(Rig& g, bool right) {
  static std::uint8_t next_id = 100;
  const auto adv = g_adv(next_id++, g.c.count(), true, Colour::blue);
  g.step_with({packet(adv, 12, 0.5)}, {{Colour::cyan, 12.0, 0.5}, {Colour::blue, 30.0, 0.3}});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::approach);
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {TAM_ROBOT_HELLO});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::in_tam);
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {right ? TAM_ROBOT_RIGHT : TAM_ROBOT_WRONG});
  for (int i = 0; i < 600 && g.c.runner_mode() == RunnerMode::exit; ++i) g.step_with({}, {});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::explore);
}

}  // namespace

TEST(Mark1Params, RejectsOutOfRangeValues) {
  FakeRobot r;
  tsswarm::controller::Mark1Params p;
  p.tasks = 8;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p.tasks = 2;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p = {};
  p.speed_cm_s = 20;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p = {};
  p.inhibition_leave_probability = 1.5;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p = {};
  p.tail_probe_cm = -1;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p = {};
  p.link_alignment_stop_deg = -2;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
  p = {};
  p.link_keep_predecessor_s = -1;
  EXPECT_THROW(Mark1Controller(r.devices(), p), std::invalid_argument);
}

TEST(Mark1Runner, StartsAsASilentUnlitRunner) {
  Rig g;
  g.step();
  EXPECT_EQ(g.c.role(), Role::runner);
  EXPECT_EQ(g.r.rgb.c, Colour::off);
  EXPECT_EQ(g.r.rab_tx.mask, 0);
}

TEST(Mark1Guardian, PositiveFeedbackMakesTheFirstGuardianAndTail) {
  Rig g;
  ASSERT_GE(become_guardian(g, true), 0);
  EXPECT_EQ(g.c.condition(), 0);
  EXPECT_TRUE(g.c.confident());
  EXPECT_TRUE(g.c.acting_as_tail());
  g.step();
  EXPECT_EQ(g.r.rgb.c, Colour::cyan);
  const auto m = g.sent(0);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->gua);
  EXPECT_EQ(m->cnd_cnt, 0);
  EXPECT_TRUE(m->conf);
  EXPECT_EQ(m->colour, m1::colour_code(Colour::green));
  EXPECT_TRUE(m->chain);
  EXPECT_TRUE(m->tail);
  // T_DIR on exactly one emitter: the guardian's right-hand side (-90 deg).
  int dir_emitters = 0;
  for (int e = 0; e < 12; ++e) {
    const auto x = g.sent(e);
    ASSERT_TRUE(x);
    if (x->dir_feed) {
      ++dir_emitters;
      EXPECT_EQ(e, tsswarm::hal::rab_emitter_for_bearing(-kPi / 2));
    }
  }
  EXPECT_EQ(dir_emitters, 1);
}

TEST(Mark1Guardian, NegativeFeedbackWaitsIsolated) {
  Rig g;
  ASSERT_GE(become_guardian(g, false), 0);
  EXPECT_EQ(g.c.condition(), 1);
  EXPECT_FALSE(g.c.confident());
  EXPECT_FALSE(g.c.acting_as_tail());
  g.step();
  const auto m = g.sent(0);
  ASSERT_TRUE(m);
  EXPECT_FALSE(m->chain);
  EXPECT_FALSE(m->tail);
  for (int e = 0; e < 12; ++e) EXPECT_FALSE(g.sent(e)->dir_feed);
}

TEST(Mark1Guardian, GntfUpdateRule) {
  Rig g;
  ASSERT_GE(become_guardian(g, false), 0);  // CND 1, CONF 0
  const auto ntf = [](std::uint8_t id, int cnt, bool feed, Colour task) {
    m1::Message m;
    m.id = id;
    m.cnd_cnt = static_cast<std::uint8_t>(cnt);
    m.dir_feed = feed;
    m.colour = m1::colour_code(task);
    return m;
  };
  // A G_NTF for another task (blue) is not ours.
  g.step_with({packet(ntf(8, 1, false, Colour::blue), 10, 0)}, {});
  EXPECT_EQ(g.c.condition(), 1);
  // Failure with CNT 1: the task is not 2nd -> CND = CNT + 1 = 2.
  g.step_with({packet(ntf(8, 1, false, Colour::green), 10, 0)}, {});
  EXPECT_EQ(g.c.condition(), 2);
  EXPECT_FALSE(g.c.confident());
  // The same runner repeating its G_NTF is applied once.
  g.step_with({packet(ntf(8, 2, false, Colour::green), 10, 0)}, {});
  EXPECT_EQ(g.c.condition(), 2);
  // Success with CNT 3 (incremented by this task): CONF = 1, CND = CNT - 1.
  g.step_with({packet(ntf(9, 3, true, Colour::green), 10, 0)}, {});
  EXPECT_TRUE(g.c.confident());
  EXPECT_EQ(g.c.condition(), 2);
  // Once confident, G_NTFs change nothing.
  g.step_with({packet(ntf(10, 0, false, Colour::green), 10, 0)}, {});
  EXPECT_TRUE(g.c.confident());
  EXPECT_EQ(g.c.condition(), 2);
  g.step();
  EXPECT_EQ(g.sent(0)->cnd_cnt, 2);
  EXPECT_TRUE(g.sent(0)->conf);
}

TEST(Mark1Guardian, EchoesInhibitionForItsTaskOnly) {
  Rig g;
  ASSERT_GE(become_guardian(g, false), 0);
  m1::Message inh;
  inh.id = 17;
  inh.inh = true;
  inh.colour = m1::colour_code(Colour::red);
  g.step_with({packet(inh, 10, 0)}, {});
  EXPECT_FALSE(g.sent(0)->inh);
  inh.colour = m1::colour_code(Colour::green);
  g.step_with({packet(inh, 10, 0)}, {});
  ASSERT_TRUE(g.sent(0)->inh);
  EXPECT_EQ(g.sent(0)->id, 17);  // addressed to the initiator
}

TEST(Mark1Tail, FirstComeFirstServedWithTwoRequestsAtOnce) {
  Rig g;
  ASSERT_GE(become_guardian(g, true), 0);  // guardian acting as tail
  m1::Message req7, req9;
  req7.id = 7;
  req7.req_res = true;
  req9.id = 9;
  req9.req_res = true;
  g.step_with({packet(req7, 12, -1.5), packet(req9, 14, -1.6)}, {});
  auto m = g.sent(0);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->req_res);  // T_RES ...
  EXPECT_EQ(m->id, 7);      // ... for the first request
  EXPECT_TRUE(m->tail);
  // Runner 9 insists: still 7.
  g.step_with({packet(req9, 14, -1.6)}, {});
  EXPECT_EQ(g.sent(0)->id, 7);
  // 7's T_ACK: the guardian stops being tail and stops T_DIR.
  m1::Message ack;
  ack.id = 7;
  ack.tail = true;
  g.step_with({packet(ack, 12, -1.5)}, {});
  EXPECT_FALSE(g.c.acting_as_tail());
  g.step();
  for (int e = 0; e < 12; ++e) {
    EXPECT_FALSE(g.sent(e)->tail);
    EXPECT_FALSE(g.sent(e)->dir_feed);
  }
}

TEST(Mark1Tail, ResponseExpiresWithoutAck) {
  Rig g;
  ASSERT_GE(become_guardian(g, true), 0);
  m1::Message req;
  req.id = 7;
  req.req_res = true;
  g.step_with({packet(req, 12, -1.5)}, {});
  EXPECT_EQ(g.sent(0)->id, 7);
  for (int i = 0; i < 40; ++i) g.step();
  EXPECT_TRUE(g.c.acting_as_tail());
  EXPECT_FALSE(g.sent(0)->req_res);  // offering again (T_DIR)
  EXPECT_EQ(g.sent(0)->id, 42);
}


TEST(Mark1Tail, RunnerJoinsThroughTheTProtocol) {
  Rig g;
  join_as_tail(g);
  g.step_with({}, {{Colour::cyan, 15.0, kPi}});
  EXPECT_EQ(g.r.rgb.c, Colour::magenta);
  const auto m = g.sent(0);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->tail);
  EXPECT_EQ(m->link_no, 1);
  EXPECT_EQ(m1::sender(*m), m1::Sender::tail);
}

TEST(Mark1Runner, RequestExpiresWhenAnotherRunnerIsChosen) {
  Rig g;
  m1::Message tdir = g_adv(5, 0, true, Colour::red);
  tdir.tail = true;
  tdir.dir_feed = true;
  g.step_with({packet(tdir, 15, kPi)}, {{Colour::cyan, 15.0, kPi}});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::request);
  m1::Message tres = tdir;
  tres.dir_feed = false;
  tres.req_res = true;
  tres.id = 99;
  g.step_with({packet(tres, 15, kPi)}, {{Colour::cyan, 15.0, kPi}});
  EXPECT_EQ(g.c.runner_mode(), RunnerMode::explore);
  EXPECT_EQ(g.c.role(), Role::runner);
}

TEST(Mark1Runner, FarTdirIsIgnored) {
  Rig g;
  m1::Message tdir = g_adv(5, 0, true, Colour::red);
  tdir.tail = true;
  tdir.dir_feed = true;
  // Heard but the guardian is not seen near: a T_DIR from far away.
  g.step_with({packet(tdir, 15, kPi)}, {});
  EXPECT_EQ(g.c.runner_mode(), RunnerMode::explore);
}


TEST(Mark1Link, HoldsStillInsideTheTolerances) {
  Rig g;
  make_link(g);
  g.step_with({}, {{Colour::yellow, 15.0, 0.0}, {Colour::cyan, 16.0, kPi - 0.1}});
  EXPECT_EQ(g.r.wheels.s.left_cm_s, 0.0);
  EXPECT_EQ(g.r.wheels.s.right_cm_s, 0.0);
  EXPECT_EQ(g.r.rgb.c, Colour::yellow);
}

TEST(Mark1Link, DistanceAdjustmentTowardsAFarNeighbour) {
  Rig g;
  make_link(g);
  g.step_with({}, {{Colour::yellow, 26.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  EXPECT_GT(forward(g), 0.0);
  EXPECT_NEAR(turning(g), 0.0, 1e-9);
}

TEST(Mark1Link, DistanceAdjustmentAwayFromACloseNeighbour) {
  Rig g;
  make_link(g);
  g.step_with({}, {{Colour::yellow, 8.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  EXPECT_LT(forward(g), 0.0);  // backwards, away from the one in front
}

TEST(Mark1Link, AlignmentTowardsTheMeanBearing) {
  Rig g;
  make_link(g);
  // Neighbours at +90 and 180 deg: bent by 90 deg; the mean is at +135 deg,
  // which the link reaches backing up while turning.
  g.step_with({}, {{Colour::yellow, 15.0, kPi / 2}, {Colour::cyan, 15.0, kPi}});
  EXPECT_NE(turning(g), 0.0);
}

TEST(Mark1Link, FreezesWhenTheBranchIsEstablished) {
  tsswarm::controller::Mark1Params thesis;
  thesis.link_close_gaps_when_established = false;  // the thesis's rule
  Rig g(thesis);
  make_link(g);
  m1::Message est;
  est.id = 50;
  est.brn = 0;
  est.link_no = 2;
  est.est = true;
  g.step_with({packet(est, 26, 0)}, {{Colour::yellow, 26.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  EXPECT_TRUE(g.c.established());
  EXPECT_EQ(forward(g), 0.0);
  EXPECT_TRUE(g.sent(0)->est);  // relayed
  // An established flag from another branch would not have frozen it.
  Rig h;
  make_link(h);
  est.brn = 1;
  h.step_with({packet(est, 26, 0)}, {{Colour::yellow, 26.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  EXPECT_FALSE(h.c.established());
}

TEST(Mark1Link, EstablishedLinkOnlyClosesGapsByDefault) {
  Rig g;
  make_link(g);
  m1::Message est;
  est.id = 50;
  est.brn = 0;
  est.link_no = 2;
  est.est = true;
  // A gap: closed.
  g.step_with({packet(est, 26, 0)}, {{Colour::yellow, 26.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  ASSERT_TRUE(g.c.established());
  EXPECT_GT(forward(g), 0.0);
  // Too close (both neighbours identified): not widened.
  const m1::Message guardian = g_adv(5, 0, true, Colour::red);
  g.step_with({packet(est, 8, 0), packet(guardian, 15, kPi)}, {{Colour::yellow, 8.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  EXPECT_EQ(forward(g), 0.0);
  EXPECT_EQ(turning(g), 0.0);
  // Bent: no alignment once established.
  g.step_with({packet(est, 15, kPi / 2), packet(guardian, 15, kPi)},
              {{Colour::yellow, 15.0, kPi / 2}, {Colour::cyan, 15.0, kPi}});
  EXPECT_EQ(turning(g), 0.0);
}

TEST(Mark1Link, EstablishedLinkClosesGapsOnlyTowardsItsOwnNeighbours) {
  tsswarm::controller::Mark1Params own;
  own.link_gaps_own_neighbours_only = true;
  Rig g(own);
  make_link(g);
  m1::Message est;
  est.id = 50;
  est.brn = 0;
  est.link_no = 2;
  est.est = true;
  g.step_with({packet(est, 15, 0)}, {{Colour::yellow, 15.0, 0.0}, {Colour::cyan, 15.0, kPi}});
  ASSERT_TRUE(g.c.established());
  // Its neighbours unheard this step; the nearest chain members the camera
  // sees are another branch's (a crossing): no pull towards them.
  g.step_with({}, {{Colour::yellow, 26.0, kPi / 2}, {Colour::yellow, 28.0, -kPi / 2}});
  EXPECT_EQ(forward(g), 0.0);
  EXPECT_EQ(turning(g), 0.0);
  // Its own successor, identified and 26 cm away: the gap is closed.
  m1::Message other;
  other.id = 77;
  other.brn = 1;
  other.link_no = 3;
  other.est = true;
  g.step_with({packet(est, 26, 0.0), packet(other, 20, kPi / 2)},
              {{Colour::yellow, 20.0, kPi / 2}, {Colour::yellow, 26.0, 0.0}});
  EXPECT_GT(forward(g), 0.0);
  EXPECT_NEAR(turning(g), 0.0, 1e-9);
}

// The runner's decision at a guardian, for every CND / CONF / CNT case.
struct GadvCase {
  int cnt, cnd;
  bool conf, perform;
};

class Mark1RunnerGadv : public ::testing::TestWithParam<GadvCase> {};

TEST_P(Mark1RunnerGadv, PerformsIffTheRuleSaysSo) {
  const auto c = GetParam();
  Rig g;
  for (int i = 0; i < c.cnt; ++i) perform_at_guardian(g, true);
  ASSERT_EQ(g.c.count(), c.cnt);
  // Walk away from guardian 5 so that a new guardian (id 6) is met.
  const auto adv = g_adv(6, c.cnd, c.conf, Colour::red);
  g.step_with({packet(adv, 12, 0.4)}, {{Colour::cyan, 12.0, 0.4}, {Colour::red, 30.0, 0.3}});
  EXPECT_EQ(g.c.runner_mode() == RunnerMode::approach, c.perform)
      << "CNT " << c.cnt << " CND " << c.cnd << " CONF " << c.conf;
}

INSTANTIATE_TEST_SUITE_P(AllCases, Mark1RunnerGadv,
                         ::testing::Values(GadvCase{0, 0, true, true}, GadvCase{0, 1, true, false},
                                           GadvCase{0, 1, false, false}, GadvCase{0, 0, false, true},
                                           GadvCase{1, 1, true, true}, GadvCase{1, 0, true, false},
                                           GadvCase{1, 2, true, false}, GadvCase{1, 1, false, true},
                                           GadvCase{1, 2, false, false}, GadvCase{2, 1, false, true},
                                           GadvCase{2, 2, true, true}, GadvCase{2, 3, false, false}));

TEST(Mark1Runner, CountWrapsAfterAWholeSequenceAndWrongTasksDoNotCount) {
  Rig g;
  perform_at_guardian(g, true);
  EXPECT_EQ(g.c.count(), 1);
  perform_at_guardian(g, false);
  EXPECT_EQ(g.c.count(), 1);
  perform_at_guardian(g, true);
  EXPECT_EQ(g.c.count(), 2);
  perform_at_guardian(g, true);  // 3rd of m = 3: a whole sequence
  EXPECT_EQ(g.c.count(), 0);
}

TEST(Mark1Runner, IgnoresTheGuardianItJustVisited) {
  Rig g;
  const auto adv = g_adv(5, 0, true, Colour::blue);
  g.step_with({packet(adv, 12, 0.5)}, {{Colour::cyan, 12.0, 0.5}, {Colour::blue, 30.0, 0.3}});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::approach);
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {TAM_ROBOT_HELLO});
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {TAM_ROBOT_WRONG});
  for (int i = 0; i < 600 && g.c.runner_mode() == RunnerMode::exit; ++i) g.step_with({}, {});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::explore);
  g.step_with({packet(adv, 12, 0.5)}, {{Colour::cyan, 12.0, 0.5}, {Colour::blue, 30.0, 0.3}});
  EXPECT_EQ(g.c.runner_mode(), RunnerMode::explore);
}

TEST(Mark1Runner, SendsGntfAfterPerforming) {
  Rig g;
  perform_at_guardian(g, true);
  const auto m = g.sent(0);
  ASSERT_TRUE(m);
  EXPECT_EQ(m1::sender(*m), m1::Sender::runner);
  EXPECT_TRUE(m->dir_feed);  // FEED
  EXPECT_EQ(m->cnd_cnt, 1);  // CNT including this task
  EXPECT_EQ(m->colour, m1::colour_code(Colour::blue));
  EXPECT_FALSE(m->inh || m->req_res || m->tail);
}

