// The Mark II protocol handlers (thesis §4.1) driven alone with scripted
// sensor input, in the style of test_mark1_protocols.cpp: a runner entering
// an unattended TAM and becoming a guardian; a guardian fed ring messages for
// the election, the labelling and the search; a guardian fed SEQ_NTFs; links
// and tails relaying the ring state; a runner meeting guardians of the
// search. The robot is brought into each role through its own state machine
// (performing a task, being reached by a branch, joining a branch), never by
// poking state. Packets are built with the Mark II codec and what the robot
// sends is decoded with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fake_devices.hpp"
#include "mark1_rig.hpp"
#include "tsswarm/controller/mark1_controller.hpp"
#include "tsswarm/controller/mark1_message.hpp"
#include "tsswarm/controller/mark1_params.hpp"
#include "tsswarm/controller/mark2_search.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace m1 = tsswarm::controller::mark1;
namespace m2 = tsswarm::controller::mark2;
using tsswarm::controller::Mark1Controller;
using tsswarm::controller::Mark1Params;
using tsswarm::controller::Role;
using tsswarm::controller::RunnerMode;
using tsswarm::controller::Variant;
using tsswarm::hal::Blob;
using tsswarm::hal::Colour;
using tsswarm::hal::RabPacket;
using tsswarm::testing::FakeRobot;
using Phase = Mark1Controller::Mark2Phase;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint8_t kId = 42;  // the robot under test
constexpr int kEmitters = tsswarm::hal::kRabEmitterCount;

Mark1Params mark2_params(int m = 3) {
  Mark1Params p;
  p.variant = Variant::mark2;
  p.tasks = m;
  return p;
}

// The Mark I rig (mark1_rig.hpp) with a Mark II controller.
struct Rig : tsswarm::testing::mark1_rig::Rig {
  explicit Rig(int m = 3) : tsswarm::testing::mark1_rig::Rig(mark2_params(m)) {}
  // A guardian's broadcast away from its T_DIR emitter (its left-hand side:
  // its own branch starts on the right).
  std::optional<m1::Message> broadcast() const { return sent(tsswarm::hal::rab_emitter_for_bearing(kPi / 2)); }
};

RabPacket packet(const m1::Message& m, double range_cm, double bearing) {
  return {m1::encode(m, m1::Layout::mark2), range_cm, bearing};
}

// The ring states (mark2_guardian.cpp): ELECT, M4PI, SOURCE_ID.
struct Ring {
  bool elect;
  std::uint8_t m4pi;
  std::uint8_t source_id;
  bool solved = false;
};
Ring candidate(std::uint8_t id) { return {true, 0, id}; }
Ring label_msg(int label) { return {true, 3, static_cast<std::uint8_t>(label)}; }
Ring search_msg(int m4pi, std::uint8_t source, bool solved = false) {
  return {false, static_cast<std::uint8_t>(m4pi), source, solved};
}
constexpr Ring kNothingYet{true, 1, 0};

m1::Message with_ring(m1::Message m, Ring s) {
  m.elect = s.elect;
  m.m4pi = s.m4pi;
  m.source_id = s.source_id;
  m.solved = s.solved;
  return m;
}

// A link (or tail) of branch `tag` at position `link_no`, relaying `s`.
m1::Message member(std::uint8_t id, int tag, int link_no, Ring s, bool tail = false) {
  m1::Message m;
  m.id = id;
  m.brn = static_cast<std::uint8_t>(tag);
  m.link_no = static_cast<std::uint8_t>(link_no);
  m.est = true;
  m.tail = tail;
  return with_ring(m, s);
}

// A guardian's ring message: search messages carry CND.
m1::Message guardian(std::uint8_t id, Colour task, Ring s, int cnd = 0) {
  m1::Message m;
  m.id = id;
  m.gua = true;
  m.est = true;
  m.colour = m1::colour_code(task);
  m.cnd_cnt = static_cast<std::uint8_t>(cnd);
  return with_ring(m, s);
}

// A runner's SEQ_NTF: the verdict on candidate `m4pi`, for the guardian of `task`.
m1::Message seq_ntf(std::uint8_t id, int m4pi, bool right, Colour task) {
  m1::Message m;
  m.id = id;
  m.seq_ntf = true;
  m.dir_feed = right;
  m.m4pi = static_cast<std::uint8_t>(m4pi);
  m.colour = m1::colour_code(task);
  return m;
}

// The guardian under test guards green (code 2): its branch tag is 1. The
// branch that reaches it is red's (tag 0), whose last member is LNK_NO 3.
constexpr Colour kTask = Colour::green;
constexpr int kOwnTag = 1;
constexpr int kInTag = 0;
constexpr int kInLinkNo = 3;
constexpr std::uint8_t kPredId = 60;

// Runner -> guardian through an unattended TAM: sees the LED, enters, hears
// HELLO (answers with its ID), WORKING (answers with its count byte), DONE,
// drives out.
void become_guardian(Rig& g, Colour task = kTask) {
  for (int i = 0; i < 5; ++i) g.step_with({}, {{task, 20.0, 0.0}});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::approach);
  g.step_with({}, {{task, 5.0, 0.0}}, {TAM_ROBOT_HELLO});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::in_tam);
  ASSERT_FALSE(g.r.tam.sent.empty());
  EXPECT_EQ(g.r.tam.sent.back(), kId);  // HELLO -> its ID
  g.step_with({}, {{task, 5.0, 0.0}}, {TAM_ROBOT_WORKING});
  EXPECT_EQ(g.r.tam.sent.back(), tam_robot_count_byte(kId, 0));  // WORKING -> count byte, CNT 0
  g.step_with({}, {{task, 5.0, 0.0}}, {TAM_ROBOT_DONE});
  for (int i = 0; i < 600 && g.c.role() != Role::guardian; ++i) g.step_with({});
  ASSERT_EQ(g.c.role(), Role::guardian);
}

// The predecessor (red's link 3) relays ring state `s` for one step.
void relay(Rig& g, Ring s) { g.step_with({packet(member(kPredId, kInTag, kInLinkNo, s), 15, 1.0)}); }

// Red's tail (LNK_NO 3) asks the guardian to close its branch.
void establish(Rig& g) {
  const auto close = member(kPredId, kInTag, kInLinkNo, candidate(7), true);
  auto req = close;
  req.req_res = true;  // T_RES addressed to the guardian
  req.id = kId;
  req.est = false;
  g.step_with({packet(req, 15, 1.0)}, {{Colour::magenta, 15.0, 1.0}});
  ASSERT_TRUE(g.c.established());
}

// The guardian becomes the leader (its own ID went round) and starts the
// search (label a came back).
void make_searching_leader(Rig& g, int m = 3) {
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  relay(g, candidate(kId));
  ASSERT_TRUE(g.c.mark2_leader());
  relay(g, label_msg(0));
  ASSERT_EQ(g.c.mark2_phase(), Phase::search);
  ASSERT_EQ(g.c.mark2_label(), m - 1);
}

}  // namespace

// ---------------------------------------------------------------- params

TEST(Mark2Params, SequencesThreeOrFourTasks) {
  FakeRobot r;
  EXPECT_THROW(Mark1Controller(r.devices(), mark2_params(5)), std::invalid_argument);
  EXPECT_THROW(Mark1Controller(r.devices(), mark2_params(2)), std::invalid_argument);
  for (int m : {3, 4}) {
    Mark1Controller c(r.devices(), mark2_params(m));
    EXPECT_EQ(c.variant(), Variant::mark2);
  }
  // Five tasks are a Mark I limit only.
  Mark1Params mark1;
  mark1.tasks = 5;
  EXPECT_NO_THROW(Mark1Controller(r.devices(), mark1));
}

// ---------------------------------------------------------------- becoming a guardian

TEST(Mark2Guardian, UnattendedTamMakesACandidateGuardianActingAsTail) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  EXPECT_TRUE(g.c.acting_as_tail());
  EXPECT_FALSE(g.c.established());
  EXPECT_FALSE(g.c.confident());
  EXPECT_EQ(g.c.mark2_phase(), Phase::election);
  EXPECT_EQ(g.c.task_colour(), kTask);
  g.step();
  EXPECT_EQ(g.r.rgb.c, Colour::cyan);
  int dir_emitters = 0;
  for (int e = 0; e < kEmitters; ++e) {
    const auto m = g.sent(e);
    ASSERT_TRUE(m) << "emitter " << e;
    EXPECT_EQ(m1::sender(*m), m1::Sender::guardian);
    EXPECT_TRUE(m->gua);
    EXPECT_TRUE(m->tail);
    EXPECT_TRUE(m->elect);
    EXPECT_EQ(m->m4pi, 0);  // election candidate ...
    EXPECT_EQ(m->source_id, kId);  // ... with its own ID
    EXPECT_EQ(m->colour, m1::colour_code(kTask));
    EXPECT_EQ(m->brn, kOwnTag);  // decoded: its branch tag
    EXPECT_FALSE(m->conf);
    EXPECT_FALSE(m->est);
    EXPECT_EQ(m->id, kId);
    if (m->dir_feed) {
      ++dir_emitters;
      EXPECT_EQ(e, tsswarm::hal::rab_emitter_for_bearing(-kPi / 2));
    }
  }
  EXPECT_EQ(dir_emitters, 1);
  // No CONF bit on the air: DATA[2][7] is GUA.
  const auto raw = g.r.rab_tx.data[0];
  EXPECT_EQ(raw[2] & 0x80u, 0x80u);
}

// ---------------------------------------------------------------- election and labelling

TEST(Mark2Election, AnotherBranchsTailClosingSetsTheRingPredecessor) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  g.step();
  auto m = g.broadcast();
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->est);
  EXPECT_TRUE(m->elect);
  EXPECT_EQ(m->source_id, kId);  // the tail relayed a smaller ID (7): swallowed
  // Its own branch is still its to grow.
  EXPECT_TRUE(g.c.acting_as_tail());
}

TEST(Mark2Election, RelaysALargerCandidate) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  relay(g, candidate(99));
  auto m = g.broadcast();
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->elect);
  EXPECT_EQ(m->m4pi, 0);
  EXPECT_EQ(m->source_id, 99);
  EXPECT_FALSE(g.c.mark2_leader());
  // A smaller one after it changes nothing (the maximum is kept).
  relay(g, candidate(50));
  EXPECT_EQ(g.broadcast()->source_id, 99);
  // Nor does "nothing yet" from the predecessor.
  relay(g, kNothingYet);
  EXPECT_EQ(g.broadcast()->source_id, 99);
  EXPECT_EQ(g.c.mark2_phase(), Phase::election);
}

class Mark2Leader : public ::testing::TestWithParam<int> {};

TEST_P(Mark2Leader, OwnIdBackMeansLeaderLabelledLastThenSearchOnLabelA) {
  const int m = GetParam();
  Rig g(m);
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  relay(g, candidate(kId));
  EXPECT_TRUE(g.c.mark2_leader());
  EXPECT_EQ(g.c.mark2_label(), m - 1);
  EXPECT_EQ(g.c.mark2_phase(), Phase::labelling);
  auto b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->elect);
  EXPECT_EQ(b->m4pi, 3);
  EXPECT_EQ(b->source_id, m - 1);
  // Its own candidate ID still coming round, and labels other than a, change
  // nothing.
  relay(g, candidate(kId));
  relay(g, label_msg(1));
  EXPECT_EQ(g.c.mark2_phase(), Phase::labelling);
  EXPECT_EQ(g.broadcast()->source_id, m - 1);
  // Label a (0) came back round: the search starts at candidate 0.
  relay(g, label_msg(0));
  EXPECT_EQ(g.c.mark2_phase(), Phase::search);
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
  EXPECT_EQ(g.c.mark2_upi(), 0);
  b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->elect);
  EXPECT_EQ(b->m4pi, 0);
  EXPECT_FALSE(b->solved);
  EXPECT_EQ(b->cnd_cnt, m2::position(m, 0, m - 1));
  EXPECT_EQ(b->cnd_cnt, m - 1);  // candidate 0 = a, b, ..., so the last label is last
  EXPECT_EQ(b->source_id, kId);
}

INSTANTIATE_TEST_SUITE_P(ThreeAndFourTasks, Mark2Leader, ::testing::Values(3, 4));

TEST(Mark2Election, NonLeaderTakesTheLabelBelowItsPredecessors) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  relay(g, candidate(99));
  relay(g, label_msg(2));  // the leader (c) is our predecessor's origin
  EXPECT_FALSE(g.c.mark2_leader());
  EXPECT_EQ(g.c.mark2_label(), 1);
  EXPECT_EQ(g.c.mark2_phase(), Phase::labelling);
  auto b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->elect);
  EXPECT_EQ(b->m4pi, 3);
  EXPECT_EQ(b->source_id, 1);
  // A label after it changes nothing.
  relay(g, label_msg(1));
  EXPECT_EQ(g.c.mark2_label(), 1);
  // The leader's search reaches us.
  relay(g, search_msg(0, 99));
  EXPECT_EQ(g.c.mark2_phase(), Phase::search);
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
  b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->elect);
  EXPECT_EQ(b->m4pi, 0);
  EXPECT_EQ(b->cnd_cnt, m2::position(3, 0, 1));
  EXPECT_EQ(b->source_id, kId);
}

TEST(Mark2Election, NonLeaderJoinsTheSearchAtItsPredecessorsM4pi) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  relay(g, label_msg(1));
  ASSERT_EQ(g.c.mark2_label(), 0);
  // The predecessor has already switched once.
  relay(g, search_msg(1, 99));
  EXPECT_EQ(g.c.mark2_phase(), Phase::search);
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.c.mark2_upi(), 1);
  const auto b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_EQ(b->m4pi, 1);
  EXPECT_EQ(b->cnd_cnt, m2::position(3, 1, 0));
}

TEST(Mark2Election, OnlyTheRingPredecessorIsHeard) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));
  struct Other {
    const char* what;
    m1::Message (*make)(Ring);
  };
  const Other others[] = {
      {"another branch's member with our predecessor's LNK_NO",
       [](Ring s) { return member(61, 2, kInLinkNo, s); }},
      {"our own branch's member", [](Ring s) { return member(62, kOwnTag, kInLinkNo, s); }},
      {"our predecessor's predecessor", [](Ring s) { return member(63, kInTag, kInLinkNo - 1, s); }},
      {"a member after our predecessor", [](Ring s) { return member(64, kInTag, kInLinkNo + 1, s); }},
      {"another guardian", [](Ring s) { return guardian(65, Colour::red, s); }},
  };
  for (const auto& o : others) {
    SCOPED_TRACE(o.what);
    for (const Ring s : {candidate(99), candidate(kId), label_msg(2), search_msg(1, 99)}) {
      g.step_with({packet(o.make(s), 15, 2.0)});
      EXPECT_EQ(g.c.mark2_phase(), Phase::election);
      EXPECT_FALSE(g.c.mark2_leader());
      EXPECT_EQ(g.c.mark2_label(), -1);
      EXPECT_EQ(g.broadcast()->source_id, kId);
    }
  }
  // The real predecessor still is.
  relay(g, candidate(99));
  EXPECT_EQ(g.broadcast()->source_id, 99);
}

TEST(Mark2Election, OwnBranchsTailCannotCloseOnItsOrigin) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  auto req = member(70, kOwnTag, 4, kNothingYet, true);
  req.req_res = true;
  req.id = kId;
  req.est = false;
  g.step_with({packet(req, 15, 1.0)}, {{Colour::magenta, 15.0, 1.0}});
  EXPECT_FALSE(g.c.established());
  EXPECT_FALSE(g.broadcast()->est);
  // Not established, so nothing is a ring predecessor yet.
  g.step_with({packet(member(70, kOwnTag, 4, candidate(99)), 15, 1.0)});
  EXPECT_EQ(g.broadcast()->source_id, kId);
  // Another branch's tail is accepted afterwards.
  ASSERT_NO_FATAL_FAILURE(establish(g));
}

// ---------------------------------------------------------------- search at the guardian

TEST(Mark2Search, WrongReportSwitchesOncePerRunnerVisit) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(make_searching_leader(g));  // label c (2) of 3
  g.step_with({packet(seq_ntf(9, 0, false, kTask), 12, 0.3)});
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.c.mark2_switches(), 1);
  EXPECT_EQ(g.c.mark2_upi(), 1);
  auto b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_FALSE(b->elect);
  EXPECT_EQ(b->m4pi, 1);
  EXPECT_EQ(b->cnd_cnt, m2::position(3, 1, 2));  // acb: c is second
  EXPECT_EQ(b->cnd_cnt, 1);
  EXPECT_EQ(b->source_id, kId);
  // The same runner's SEQ_NTF repeated while it revolves (even if it had
  // heard of the switch meanwhile): applied once.
  g.idle(10);
  g.step_with({packet(seq_ntf(9, 1, false, kTask), 12, 0.3)});
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.c.mark2_switches(), 1);
  // Long after (beyond the guardian's memory), the same runner is heard again.
  g.idle(250);
  g.step_with({packet(seq_ntf(9, 1, false, kTask), 12, 0.3)});
  EXPECT_EQ(g.c.mark2_switches(), 2);
  EXPECT_EQ(g.c.mark2_m4pi(), 2);
  EXPECT_EQ(g.broadcast()->cnd_cnt, m2::position(3, 2, 2));
}

TEST(Mark2Search, StaleAndMisaddressedReportsAreIgnored) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(make_searching_leader(g));
  g.step_with({packet(seq_ntf(9, 0, false, kTask), 12, 0.3)});
  ASSERT_EQ(g.c.mark2_m4pi(), 1);
  // A verdict on the candidate before: stale.
  g.step_with({packet(seq_ntf(10, 0, false, kTask), 12, 0.3)});
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  // For another task's guardian.
  g.step_with({packet(seq_ntf(11, 1, false, Colour::blue), 12, 0.3)});
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.c.mark2_switches(), 1);
  EXPECT_FALSE(g.c.mark2_solved());
}

TEST(Mark2Search, RightReportSolvesAndLaterReportsAreIgnored) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(make_searching_leader(g));
  g.step_with({packet(seq_ntf(9, 0, false, kTask), 12, 0.3)});
  ASSERT_EQ(g.c.mark2_m4pi(), 1);
  g.step_with({packet(seq_ntf(12, 1, true, kTask), 12, 0.3)});
  EXPECT_TRUE(g.c.mark2_solved());
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  auto b = g.broadcast();
  ASSERT_TRUE(b);
  EXPECT_TRUE(b->solved);
  EXPECT_FALSE(b->elect);
  EXPECT_EQ(b->m4pi, 1);
  EXPECT_EQ(b->cnd_cnt, m2::position(3, 1, 2));  // the policy is kept
  EXPECT_EQ(g.r.rab_tx.data[0][1] & 0x40u, 0x40u);  // SOLVED bit, DATA[1][6]
  // A wrong report afterwards, and the ring one step ahead, change nothing.
  g.step_with({packet(seq_ntf(13, 1, false, kTask), 12, 0.3)});
  relay(g, search_msg(2, 99));
  EXPECT_TRUE(g.c.mark2_solved());
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.c.mark2_switches(), 1);
  EXPECT_TRUE(g.broadcast()->solved);
}

TEST(Mark2Search, PredecessorOneAheadSwitches) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(make_searching_leader(g));
  relay(g, search_msg(0, 99));  // same: nothing
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
  relay(g, search_msg(3, 99));  // behind: nothing
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
  relay(g, search_msg(1, 99));  // one ahead: switch
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  EXPECT_EQ(g.broadcast()->cnd_cnt, m2::position(3, 1, 2));
  // Heard again (relays repeat): still one switch.
  relay(g, search_msg(1, 99));
  g.idle(20);
  relay(g, search_msg(1, 99));
  EXPECT_EQ(g.c.mark2_switches(), 1);
  // The predecessor's SOLVED at the same M4PI solves it.
  relay(g, search_msg(1, 99, true));
  EXPECT_TRUE(g.c.mark2_solved());
  EXPECT_TRUE(g.broadcast()->solved);
}

// ---------------------------------------------------------------- link relay

namespace {

// The origin of the branch joined below: red's guardian (tag 0), ID 5.
constexpr std::uint8_t kOriginId = 5;

// A runner joins red's branch as its first member (tail, LNK_NO 1) through
// the T protocol with the guardian acting as tail.
void join_first(Rig& g, Ring origin_state = candidate(kOriginId)) {
  auto tdir = guardian(kOriginId, Colour::red, origin_state);
  tdir.est = false;
  tdir.tail = true;
  tdir.dir_feed = true;
  const Blob gb{Colour::cyan, 15.0, kPi};
  g.step_with({packet(tdir, 15, kPi)}, {gb});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::request);
  ASSERT_TRUE(g.sent(0)->req_res);
  auto tres = tdir;
  tres.dir_feed = false;
  tres.req_res = true;
  tres.id = kId;
  g.step_with({packet(tres, 15, kPi)}, {gb});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::acknowledge);
  auto plain = tdir;
  plain.dir_feed = false;
  plain.tail = false;
  g.step_with({packet(plain, 15, kPi)}, {gb});
  ASSERT_EQ(g.c.role(), Role::tail);
  ASSERT_EQ(g.c.link_number(), 1);
  ASSERT_EQ(g.c.branch(), kInTag);
}

// A runner joins behind red's tail LNK_NO 1 (ID 51) as LNK_NO 2; then a new
// tail (LNK_NO 3) appears and it becomes a link.
void join_second_and_become_link(Rig& g) {
  auto tdir = member(51, kInTag, 1, kNothingYet, true);
  tdir.est = false;
  tdir.dir_feed = true;
  const Blob tb{Colour::magenta, 15.0, kPi};
  g.step_with({packet(tdir, 15, kPi)}, {tb});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::request);
  auto tres = tdir;
  tres.dir_feed = false;
  tres.req_res = true;
  tres.id = kId;
  g.step_with({packet(tres, 15, kPi)}, {tb});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::acknowledge);
  auto now_link = member(51, kInTag, 1, kNothingYet);
  now_link.est = false;
  g.step_with({packet(now_link, 15, kPi)}, {{Colour::yellow, 15.0, kPi}});
  ASSERT_EQ(g.c.role(), Role::tail);
  ASSERT_EQ(g.c.link_number(), 2);
  auto next = member(52, kInTag, 3, kNothingYet, true);
  next.est = false;
  g.step_with({packet(next, 15, 0.0)}, {{Colour::magenta, 15.0, 0.0}});
  ASSERT_EQ(g.c.role(), Role::link);
}

// The relayed fields of what the robot sends (every emitter carries them).
void expect_relays(const Rig& g, Ring s) {
  for (int e = 0; e < kEmitters; ++e) {
    const auto m = g.sent(e);
    ASSERT_TRUE(m) << "emitter " << e;
    EXPECT_EQ(m->id, kId) << "a relay overwrites ID";
    EXPECT_EQ(m->elect, s.elect) << "emitter " << e;
    EXPECT_EQ(m->m4pi, s.m4pi) << "emitter " << e;
    EXPECT_EQ(m->solved, s.solved) << "emitter " << e;
    EXPECT_EQ(m->source_id, s.source_id) << "emitter " << e;
    EXPECT_EQ(m->brn, kInTag);
    EXPECT_EQ(m->link_no, g.c.link_number());
  }
}

}  // namespace

TEST(Mark2Relay, FirstMemberRelaysItsOriginGuardian) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(join_first(g));
  // Nothing relayed yet (the origin was heard only during the join).
  g.step_with({});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, kNothingYet));
  EXPECT_EQ(m1::sender(*g.sent(0)), m1::Sender::tail);
  // The origin's election message.
  g.step_with({packet(guardian(kOriginId, Colour::red, candidate(77)), 15, kPi)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, candidate(77)));
  // Lost for many steps: still sent.
  g.idle(100);
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, candidate(77)));
  // Members of other branches: ignored, however near.
  g.step_with({packet(guardian(9, Colour::green, search_msg(3, 9)), 10, 0.5),
               packet(member(80, 1, 1, label_msg(2)), 10, -0.5), packet(member(81, 2, 1, search_msg(2, 81, true)), 10, 1.5)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, candidate(77)));
  // The search state, SOLVED included.
  g.step_with({packet(guardian(kOriginId, Colour::red, search_msg(2, kOriginId, true), 1), 15, kPi)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, search_msg(2, kOriginId, true)));
}

TEST(Mark2Relay, LinkRelaysThePreviousLinkOfItsBranch) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(join_second_and_become_link(g));
  ASSERT_EQ(g.c.link_number(), 2);
  g.step_with({});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, kNothingYet));
  EXPECT_EQ(m1::sender(*g.sent(0)), m1::Sender::link);
  // LNK_NO 1 of our branch relays a label.
  g.step_with({packet(member(51, kInTag, 1, label_msg(2)), 15, kPi)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, label_msg(2)));
  // Its "nothing yet" does not undo what it relayed before.
  g.step_with({packet(member(51, kInTag, 1, kNothingYet), 15, kPi)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, label_msg(2)));
  // Not our predecessor: the origin guardian (for LNK_NO 2), our successor,
  // another branch's LNK_NO 1.
  g.step_with({packet(guardian(kOriginId, Colour::red, search_msg(1, kOriginId)), 12, kPi),
               packet(member(52, kInTag, 3, search_msg(2, 52)), 15, 0.0),
               packet(member(82, 2, 1, search_msg(3, 82, true)), 10, 1.0)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, label_msg(2)));
  // Lost for many steps.
  g.idle(150);
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, label_msg(2)));
  // The search.
  g.step_with({packet(member(51, kInTag, 1, search_msg(1, 33)), 15, kPi)});
  ASSERT_NO_FATAL_FAILURE(expect_relays(g, search_msg(1, 33)));
}

// ---------------------------------------------------------------- runner at guardians of the search

namespace {

std::uint8_t next_guardian_id() {
  static std::uint8_t id = 100;
  return id++;
}

// The runner meets a fresh guardian of blue (seen 12 cm ahead-left, its TAM
// in sight) sending `s` with CND `cnd`. Returns whether it started an approach.
bool meet(Rig& g, Ring s, int cnd) {
  const auto adv = guardian(next_guardian_id(), Colour::blue, s, cnd);
  g.step_with({packet(adv, 12, 0.5)}, {{Colour::cyan, 12.0, 0.5}, {Colour::blue, 30.0, 0.3}});
  return g.c.runner_mode() == RunnerMode::approach;
}

// Performs the task at a guardian at candidate `m4pi` with CND = CNT; the
// TAM answers `verdict` (DONE, RIGHT or WRONG). Checks the count byte.
void perform(Rig& g, int m4pi, std::uint8_t verdict) {
  const int cnt = g.c.count();
  ASSERT_TRUE(meet(g, search_msg(m4pi, 1), cnt));
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {TAM_ROBOT_HELLO});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::in_tam);
  EXPECT_EQ(g.r.tam.sent.back(), kId);
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {TAM_ROBOT_WORKING});
  EXPECT_EQ(g.r.tam.sent.back(), tam_robot_count_byte(kId, static_cast<std::uint8_t>(cnt)));
  g.step_with({}, {{Colour::blue, 5.0, 0.0}}, {verdict});
  for (int i = 0; i < 600 && g.c.runner_mode() == RunnerMode::exit; ++i) g.step_with({});
  ASSERT_EQ(g.c.runner_mode(), RunnerMode::explore);
  ASSERT_EQ(g.c.role(), Role::runner);
}

}  // namespace

TEST(Mark2Runner, IgnoresGuardiansStillElectingOrLabelling) {
  Rig g;
  for (const Ring s : {candidate(7), label_msg(0), label_msg(2)}) {
    EXPECT_FALSE(meet(g, s, 0));
    EXPECT_EQ(g.c.mark2_m4pi(), -1);
    EXPECT_EQ(g.c.count(), 0);
  }
}

TEST(Mark2Runner, PerformsIffSameCandidateAndCndEqualsCnt) {
  Rig g;
  EXPECT_FALSE(meet(g, search_msg(2, 1), 1));  // CND 1 != CNT 0: pass, but it follows M4PI 2 now
  EXPECT_EQ(g.c.mark2_m4pi(), 2);
  EXPECT_FALSE(meet(g, search_msg(2, 1), 2));
  EXPECT_EQ(g.c.runner_mode(), RunnerMode::explore);
  EXPECT_TRUE(meet(g, search_msg(2, 1), 0));
  EXPECT_EQ(g.c.mark2_m4pi(), 2);
}

TEST(Mark2Runner, DoneCountsAndAGuardianOneAheadRestartsTheAttempt) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(perform(g, 0, TAM_ROBOT_DONE));
  EXPECT_EQ(g.c.count(), 1);
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
  ASSERT_NO_FATAL_FAILURE(perform(g, 0, TAM_ROBOT_DONE));
  EXPECT_EQ(g.c.count(), 2);
  // A guardian one switch ahead: CNT 0 on its candidate (CND 2 != 0: passed).
  EXPECT_FALSE(meet(g, search_msg(1, 1), 2));
  EXPECT_EQ(g.c.count(), 0);
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
  // So the next guardian of candidate 1 with CND 0 is performed.
  EXPECT_TRUE(meet(g, search_msg(1, 1), 0));
}

TEST(Mark2Runner, AGuardianOneAheadWithCndZeroIsPerformedAtOnce) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(perform(g, 3, TAM_ROBOT_DONE));
  ASSERT_EQ(g.c.count(), 1);
  EXPECT_TRUE(meet(g, search_msg(0, 1), 0));  // 3 -> 0 is one ahead (mod 4)
  EXPECT_EQ(g.c.count(), 0);
  EXPECT_EQ(g.c.mark2_m4pi(), 0);
}

TEST(Mark2Runner, PassesAGuardianBehind) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(perform(g, 1, TAM_ROBOT_DONE));
  ASSERT_EQ(g.c.count(), 1);
  EXPECT_FALSE(meet(g, search_msg(0, 1), 1));  // has not heard of the switch: CND = CNT but passed
  EXPECT_EQ(g.c.count(), 1);
  EXPECT_EQ(g.c.mark2_m4pi(), 1);
}

class Mark2RunnerVerdict : public ::testing::TestWithParam<bool> {};

TEST_P(Mark2RunnerVerdict, MthTaskSendsSeqNtfToItsGuardian) {
  const bool right = GetParam();
  Rig g;
  ASSERT_NO_FATAL_FAILURE(perform(g, 2, TAM_ROBOT_DONE));
  ASSERT_NO_FATAL_FAILURE(perform(g, 2, TAM_ROBOT_DONE));
  ASSERT_EQ(g.c.count(), 2);
  ASSERT_NO_FATAL_FAILURE(perform(g, 2, right ? TAM_ROBOT_RIGHT : TAM_ROBOT_WRONG));
  EXPECT_EQ(g.c.count(), 0);
  EXPECT_EQ(g.c.mark2_m4pi(), 2);  // same candidate until told of a switch
  const auto check_ntf = [&] {
    for (int e = 0; e < kEmitters; ++e) {
      const auto m = g.sent(e);
      ASSERT_TRUE(m) << "emitter " << e;
      EXPECT_EQ(m1::sender(*m), m1::Sender::runner);
      EXPECT_TRUE(m->seq_ntf);
      EXPECT_EQ(m->dir_feed, right);  // FEED
      EXPECT_EQ(m->m4pi, 2);
      EXPECT_EQ(m->colour, m1::colour_code(Colour::blue));
      EXPECT_EQ(m->id, kId);
      EXPECT_FALSE(m->inh || m->req_res || m->tail);
    }
  };
  ASSERT_NO_FATAL_FAILURE(check_ntf());
  // Repeated for g_ntf_s (3 s = 30 steps) ...
  g.idle(25);
  ASSERT_NO_FATAL_FAILURE(check_ntf());
  // ... and then no more.
  g.idle(10);
  for (int e = 0; e < kEmitters; ++e) {
    const auto m = g.sent(e);
    EXPECT_FALSE(m && m->seq_ntf) << "emitter " << e;
  }
}

INSTANTIATE_TEST_SUITE_P(RightAndWrong, Mark2RunnerVerdict, ::testing::Bool());

// ---------------------------------------------------------------- handover races

TEST(Mark2Election, TheFirstTailToCloseIsThePredecessorForGood) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(become_guardian(g));
  ASSERT_NO_FATAL_FAILURE(establish(g));  // red's LNK_NO 3
  // Blue's tail (tag 2) asks too, a moment later: refused, it is not heard.
  auto req = member(71, 2, 5, candidate(99), true);
  req.req_res = true;
  req.id = kId;
  req.est = false;
  g.step_with({packet(req, 15, -1.0)}, {{Colour::magenta, 15.0, -1.0}});
  g.step_with({packet(member(71, 2, 5, candidate(99)), 15, -1.0)});
  EXPECT_EQ(g.broadcast()->source_id, kId);
  relay(g, candidate(98));
  EXPECT_EQ(g.broadcast()->source_id, 98);
}

// A Mark II tail closing on a guardian becomes a link only when that guardian
// acknowledges *its* handover (a T_RES addressed to the tail's ID); a
// guardian that says EST without it took another branch's tail, and the tail
// gives up closing on it (Mark I tells by the guardian's BRN = brn + 1, which a
// Mark II guardian does not send). Without this, the loser of two branches
// reaching one guardian would believe its branch closed and the loop could
// never close.
TEST(Mark2Tail, ClosingTailDoesNotTakeAHandoverAnotherBranchGot) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(join_first(g));  // red's tail, LNK_NO 1
  // Green's guardian (ID 20), not yet reached by any branch, 25 cm ahead.
  auto b = guardian(20, Colour::green, candidate(20));
  b.est = false;
  g.step_with({packet(b, 25, 0.0)}, {{Colour::cyan, 25.0, 0.0}});
  auto m = g.sent(0);
  ASSERT_TRUE(m);
  ASSERT_TRUE(m->req_res);  // handover request ...
  ASSERT_EQ(m->id, 20);     // ... addressed to the guardian
  // Blue's tail got there first: the guardian is established, and it keeps
  // refusing us (its ring predecessor is blue's tail). Nothing it sends
  // says it took our handover.
  b.est = true;
  g.step_with({packet(b, 25, 0.0)}, {{Colour::cyan, 25.0, 0.0}});
  EXPECT_NE(g.c.role(), Role::link) << "the tail took a handover the guardian gave another branch";
  EXPECT_FALSE(g.c.established());
}

// The other side: the guardian's acknowledgement, a T_RES addressed to the
// tail (which put its own ID in SOURCE_ID of the request), makes it the
// branch's last, established link.
TEST(Mark2Tail, ClosesOnTheGuardiansAcknowledgement) {
  Rig g;
  ASSERT_NO_FATAL_FAILURE(join_first(g));
  auto b = guardian(20, Colour::green, candidate(20));
  b.est = false;
  g.step_with({packet(b, 25, 0.0)}, {{Colour::cyan, 25.0, 0.0}});
  auto m = g.sent(0);
  ASSERT_TRUE(m);
  ASSERT_TRUE(m->req_res);
  EXPECT_EQ(m->source_id, kId);  // who asks
  auto ack = b;
  ack.est = true;
  ack.req_res = true;
  ack.id = kId;
  g.step_with({packet(ack, 25, 0.0)}, {{Colour::cyan, 25.0, 0.0}});
  EXPECT_EQ(g.c.role(), Role::link);
  EXPECT_TRUE(g.c.established());
}
