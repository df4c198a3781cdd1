// The Mark II distributed search of the permutation tree (thesis §4.1,
// Fig 4.2, 4.3): the candidates and each guardian's CND, one guardian's and
// one runner's reactions, and the search of m guardians on a simulated ring
// with lossy, reordering relays and abstract runners (no space, no robots).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tsswarm/controller/mark2_search.hpp"

namespace m2 = tsswarm::controller::mark2;
using Perm = std::vector<int>;

namespace {

// The m! orderings of the labels 0..m-1 in lexicographic order, generated
// independently of the code under test.
std::vector<Perm> lexicographic(int m) {
  Perm p(static_cast<std::size_t>(m));
  std::iota(p.begin(), p.end(), 0);
  std::vector<Perm> out;
  do out.push_back(p);
  while (std::next_permutation(p.begin(), p.end()));
  return out;
}

Perm first_m(const std::array<int, m2::kMaxTasks>& c, int m) { return Perm(c.begin(), c.begin() + m); }

int index_of(const Perm& p, int label) {
  return static_cast<int>(std::find(p.begin(), p.end(), label) - p.begin());
}

std::string str(const Perm& p) {
  std::string s;
  for (int l : p) s += static_cast<char>('a' + l);
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------
// Candidates and positions

TEST(Mark2Search, FactorialOfOneToSeven) {
  const int expected[] = {1, 2, 6, 24, 120, 720, 5040};
  for (int m = 1; m <= 7; ++m) EXPECT_EQ(m2::factorial(m), expected[m - 1]) << m;
  EXPECT_THROW(m2::factorial(0), std::invalid_argument);
  EXPECT_THROW(m2::factorial(8), std::invalid_argument);
  EXPECT_THROW(m2::factorial(-1), std::invalid_argument);
}

TEST(Mark2Search, ThreeTasksFollowFigure4_2) {
  // Fig 4.2B: UPI 0 = abc, 1 = acb, 2 = bac, 3 = bca, 4 = cab, 5 = cba.
  const char* fig[] = {"abc", "acb", "bac", "bca", "cab", "cba"};
  for (int upi = 0; upi < 6; ++upi) {
    const auto c = m2::candidate(3, upi);
    EXPECT_EQ(str(first_m(c, 3)), fig[upi]) << "UPI " << upi;
    for (std::size_t pos = 3; pos < c.size(); ++pos) EXPECT_EQ(c[pos], -1) << "UPI " << upi << " unused " << pos;
  }
}

TEST(Mark2Search, FourTasksAreTheTwentyFourLexicographicPermutations) {
  const auto ref = lexicographic(4);
  ASSERT_EQ(ref.size(), 24u);
  for (int upi = 0; upi < 24; ++upi)
    EXPECT_EQ(first_m(m2::candidate(4, upi), 4), ref[static_cast<std::size_t>(upi)]) << "UPI " << upi;
  EXPECT_EQ(str(first_m(m2::candidate(4, 0), 4)), "abcd");
  EXPECT_EQ(str(first_m(m2::candidate(4, 1), 4)), "abdc");
  EXPECT_EQ(str(first_m(m2::candidate(4, 6), 4)), "bacd");
  EXPECT_EQ(str(first_m(m2::candidate(4, 23), 4)), "dcba");
}

TEST(Mark2Search, EveryTaskCountUpToSevenIsLexicographic) {
  for (int m = 1; m <= m2::kMaxTasks; ++m) {
    const auto ref = lexicographic(m);
    ASSERT_EQ(static_cast<int>(ref.size()), m2::factorial(m));
    for (int upi = 0; upi < m2::factorial(m); ++upi)
      ASSERT_EQ(first_m(m2::candidate(m, upi), m), ref[static_cast<std::size_t>(upi)]) << "m " << m << " UPI " << upi;
  }
}

TEST(Mark2Search, PositionIsWhereTheLabelStandsInTheCandidate) {
  for (int m = 3; m <= m2::kMaxTasks; ++m)
    for (int upi = 0; upi < m2::factorial(m); ++upi) {
      const auto c = m2::candidate(m, upi);
      for (int label = 0; label < m; ++label)
        ASSERT_EQ(c[static_cast<std::size_t>(m2::position(m, upi, label))], label)
            << "m " << m << " UPI " << upi << " label " << label;
    }
}

TEST(Mark2Search, GuardianBOfFigure4_3) {
  // Fig 4.3: b's task is second at UPI 0, third at UPI 1, first at UPI 2, ...
  const int cnd[] = {1, 2, 0, 0, 2, 1};
  for (int upi = 0; upi < 6; ++upi) EXPECT_EQ(m2::position(3, upi, 1), cnd[upi]) << "UPI " << upi;
}

TEST(Mark2Search, BadArgumentsAreRejected) {
  EXPECT_THROW(m2::candidate(3, -1), std::invalid_argument);
  EXPECT_THROW(m2::candidate(3, 6), std::invalid_argument);
  EXPECT_THROW(m2::candidate(4, 24), std::invalid_argument);
  EXPECT_THROW(m2::candidate(0, 0), std::invalid_argument);
  EXPECT_THROW(m2::candidate(8, 0), std::invalid_argument);
  EXPECT_THROW(m2::position(3, 0, -1), std::invalid_argument);
  EXPECT_THROW(m2::position(3, 0, 3), std::invalid_argument);
  EXPECT_THROW(m2::position(3, 6, 0), std::invalid_argument);
  EXPECT_THROW(m2::position(8, 0, 0), std::invalid_argument);
  EXPECT_THROW(m2::GuardianSearch(2, 0), std::invalid_argument);
  EXPECT_THROW(m2::GuardianSearch(8, 0), std::invalid_argument);
  EXPECT_THROW(m2::GuardianSearch(3, -1), std::invalid_argument);
  EXPECT_THROW(m2::GuardianSearch(3, 3), std::invalid_argument);
  EXPECT_THROW(m2::GuardianSearch(7, 7), std::invalid_argument);
  EXPECT_NO_THROW(m2::GuardianSearch(7, 6));
}

TEST(Mark2Search, M4piDelta) {
  EXPECT_EQ(m2::m4pi_delta(1, 1), 0);
  EXPECT_EQ(m2::m4pi_delta(1, 2), 1);
  EXPECT_EQ(m2::m4pi_delta(3, 0), 1);
  EXPECT_EQ(m2::m4pi_delta(2, 1), -1);
  EXPECT_EQ(m2::m4pi_delta(0, 3), -1);
  EXPECT_EQ(m2::m4pi_delta(0, 2), 2);
  EXPECT_EQ(m2::m4pi_delta(3, 1), 2);
}

// ---------------------------------------------------------------------------
// One guardian, one runner

TEST(Mark2Search, WrongReportsWalkAGuardianThroughTheCandidatesInOrder) {
  for (int m : {3, 4}) {
    const auto ref = lexicographic(m);
    for (int label = 0; label < m; ++label) {
      m2::GuardianSearch g(m, label);
      EXPECT_EQ(g.tasks(), m);
      EXPECT_EQ(g.label(), label);
      for (int upi = 0; upi < m2::factorial(m); ++upi) {
        ASSERT_EQ(g.switches(), upi);
        ASSERT_EQ(g.upi(), upi);
        ASSERT_EQ(g.m4pi(), upi % 4);  // thesis: M4PI = UPI mod 4
        ASSERT_EQ(g.cnd(), index_of(ref[static_cast<std::size_t>(upi)], label));
        ASSERT_FALSE(g.solved());
        ASSERT_EQ(g.on_report(g.m4pi(), false), m2::GuardianSearch::Outcome::switched);
      }
      // Past the last candidate (only a wrong report for the right sequence
      // gets here) the UPI wraps, the M4PI keeps counting switches.
      EXPECT_EQ(g.upi(), 0);
      EXPECT_EQ(g.m4pi(), m2::factorial(m) % 4);
    }
  }
}

TEST(Mark2Search, RightReportSolvesAndTheGuardianKeepsItsPolicy) {
  m2::GuardianSearch g(3, 2);
  ASSERT_EQ(g.on_report(0, false), m2::GuardianSearch::Outcome::switched);
  ASSERT_EQ(g.on_report(1, false), m2::GuardianSearch::Outcome::switched);
  EXPECT_EQ(g.on_report(2, true), m2::GuardianSearch::Outcome::solved);
  EXPECT_TRUE(g.solved());
  // Nothing moves a solved guardian: not a wrong report, not the ring.
  EXPECT_EQ(g.on_report(2, false), m2::GuardianSearch::Outcome::ignored);
  EXPECT_EQ(g.on_report(2, true), m2::GuardianSearch::Outcome::ignored);
  EXPECT_FALSE(g.on_ring(3, false));
  EXPECT_FALSE(g.on_ring(3, true));
  EXPECT_EQ(g.switches(), 2);
  EXPECT_EQ(g.upi(), 2);  // bac: c is third
  EXPECT_EQ(g.cnd(), 2);
  EXPECT_TRUE(g.solved());
}

TEST(Mark2Search, ReportWithStaleM4piIsIgnored) {
  m2::GuardianSearch g(4, 0);
  ASSERT_EQ(g.on_report(0, false), m2::GuardianSearch::Outcome::switched);
  // A second runner that tested candidate 0 too reports late: ignored.
  EXPECT_EQ(g.on_report(0, false), m2::GuardianSearch::Outcome::ignored);
  EXPECT_EQ(g.switches(), 1);
  // Neither a stale "right" nor one from a candidate not reached yet counts.
  EXPECT_EQ(g.on_report(0, true), m2::GuardianSearch::Outcome::ignored);
  EXPECT_EQ(g.on_report(2, true), m2::GuardianSearch::Outcome::ignored);
  EXPECT_EQ(g.on_report(3, false), m2::GuardianSearch::Outcome::ignored);
  EXPECT_FALSE(g.solved());
  EXPECT_EQ(g.switches(), 1);
  EXPECT_EQ(g.on_report(1, false), m2::GuardianSearch::Outcome::switched);
  EXPECT_EQ(g.switches(), 2);
}

TEST(Mark2Search, RingSwitchesOnlyOnAValueOneAhead) {
  m2::GuardianSearch g(3, 1);
  EXPECT_FALSE(g.on_ring(0, false));  // same
  EXPECT_FALSE(g.on_ring(2, false));  // two ahead: undecidable, ignored
  EXPECT_FALSE(g.on_ring(3, false));  // one behind
  EXPECT_EQ(g.switches(), 0);
  EXPECT_TRUE(g.on_ring(1, false));
  EXPECT_TRUE(g.on_ring(2, false));
  EXPECT_TRUE(g.on_ring(3, false));
  EXPECT_TRUE(g.on_ring(0, false));  // 3 -> 0 is one ahead
  EXPECT_EQ(g.switches(), 4);
  EXPECT_EQ(g.upi(), 4);
  EXPECT_EQ(g.m4pi(), 0);
  EXPECT_FALSE(g.on_ring(0, false));  // heard again: nothing
  EXPECT_EQ(g.switches(), 4);
}

TEST(Mark2Search, GuardianAheadIgnoresTheRingsOlderValue) {
  m2::GuardianSearch g(3, 0);
  ASSERT_EQ(g.on_report(0, false), m2::GuardianSearch::Outcome::switched);
  ASSERT_EQ(g.on_report(1, false), m2::GuardianSearch::Outcome::switched);
  // Its predecessor has not heard of the last switch yet, maybe not of the
  // one before either; it may even be solved there (a stale relay).
  EXPECT_FALSE(g.on_ring(1, false));
  EXPECT_FALSE(g.on_ring(1, true));
  EXPECT_FALSE(g.on_ring(0, false));
  EXPECT_FALSE(g.on_ring(0, true));
  EXPECT_EQ(g.switches(), 2);
  EXPECT_FALSE(g.solved());
}

TEST(Mark2Search, SolvedTravelsWithTheSwitchOrOnTheSameCandidate) {
  m2::GuardianSearch behind(3, 0);
  EXPECT_TRUE(behind.on_ring(1, true));  // predecessor switched and was told "right"
  EXPECT_EQ(behind.switches(), 1);
  EXPECT_TRUE(behind.solved());
  m2::GuardianSearch same(3, 0);
  EXPECT_FALSE(same.on_ring(0, true));
  EXPECT_EQ(same.switches(), 0);
  EXPECT_TRUE(same.solved());
}

TEST(Mark2Search, RunnerAdoptsTheFirstCandidateItHears) {
  m2::RunnerSearch r;
  EXPECT_EQ(r.m4pi, -1);
  EXPECT_EQ(r.cnt, 0);
  EXPECT_EQ(r.at_guardian(2, 1), m2::RunnerSearch::Visit::pass);
  EXPECT_EQ(r.m4pi, 2);
  EXPECT_EQ(r.cnt, 0);
  EXPECT_EQ(r.at_guardian(2, 0), m2::RunnerSearch::Visit::perform);
  r.task_done();
  EXPECT_EQ(r.cnt, 1);
  EXPECT_EQ(r.at_guardian(2, 0), m2::RunnerSearch::Visit::pass);  // done that one
  EXPECT_EQ(r.at_guardian(2, 1), m2::RunnerSearch::Visit::perform);
  r.task_done();
  EXPECT_EQ(r.at_guardian(2, 2), m2::RunnerSearch::Visit::perform);
  r.verdict();  // m-th task: a new attempt on the same candidate
  EXPECT_EQ(r.cnt, 0);
  EXPECT_EQ(r.m4pi, 2);
}

TEST(Mark2Search, RunnerRestartsAtCntZeroOnANewerM4pi) {
  m2::RunnerSearch r{1, 2};
  // A guardian one switch ahead, whose task is first in the new candidate.
  EXPECT_EQ(r.at_guardian(2, 0), m2::RunnerSearch::Visit::perform);
  EXPECT_EQ(r.m4pi, 2);
  EXPECT_EQ(r.cnt, 0);
  // One ahead again, task second: restart, but nothing to do here yet.
  r = {3, 1};
  EXPECT_EQ(r.at_guardian(0, 1), m2::RunnerSearch::Visit::pass);  // 3 -> 0 is newer
  EXPECT_EQ(r.m4pi, 0);
  EXPECT_EQ(r.cnt, 0);
  // Two ahead (the runner missed a whole candidate): restart as well.
  r = {0, 2};
  EXPECT_EQ(r.at_guardian(2, 0), m2::RunnerSearch::Visit::perform);
  EXPECT_EQ(r.m4pi, 2);
  EXPECT_EQ(r.cnt, 0);
}

TEST(Mark2Search, RunnerPassesAGuardianThatIsBehind) {
  m2::RunnerSearch r{1, 1};
  // The guardian has not heard of the switch yet; its old CND equals our
  // CNT, but its candidate is not ours.
  EXPECT_EQ(r.at_guardian(0, 1), m2::RunnerSearch::Visit::pass);
  EXPECT_EQ(r.m4pi, 1);
  EXPECT_EQ(r.cnt, 1);
  r = {0, 2};
  EXPECT_EQ(r.at_guardian(3, 2), m2::RunnerSearch::Visit::pass);  // 3 is behind 0
  EXPECT_EQ(r.m4pi, 0);
  EXPECT_EQ(r.cnt, 2);
}

// ---------------------------------------------------------------------------
// The search on a simulated ring (the acceptance test)
//
// m guardians on a unidirectional ring. Each arc carries the predecessor's
// broadcast (M4PI, SOLVED) through 2..5 relays; every member re-sends every
// tick the last value it heard (the guardian its own state). Each hop loses
// a transmission with probability `loss` and delivers it after 0..max_delay
// ticks, in random order within a tick, so a relay may hear an older value
// after a newer one. Runners arrive, one guardian a tick at random, do the
// task where at_guardian() says perform, and after m tasks report to the
// guardian of the last one whether the labels they performed, in order, are
// the hidden sequence (the report arrives 0..max_delay ticks later).

namespace {

struct RingConfig {
  int m = 3;
  int hidden = 0;  // UPI of the hidden sequence
  double loss = 0.0;
  int max_delay = 0;
  std::uint32_t seed = 1;
};

struct RingStats {
  long ticks_to_solve = 0;
  int max_lag = 0;               // ticks between the first and the last guardian reaching a candidate
  int lag_bound = 0;             // sum over arcs of hops: the bound with no loss and no delay
  long stale_relay_updates = 0;  // a relay heard an older value after a newer one
  long stale_reports = 0;        // reports the guardian ignored
  long sequences = 0;            // sequences completed by runners
  long right_after_solved = 0;
};

struct Msg {
  int m4pi;
  bool solved;
  long sent;  // tick at the source guardian, to recognise stale values
};

struct InFlight {
  long due;
  int arc, node;  // receiving node: 0..hops-2 a relay of the arc, hops-1 the successor guardian
  Msg msg;
};

struct Arc {
  int from, to;                            // ring positions
  std::vector<std::optional<Msg>> relays;  // hops - 1 relays
  int hops() const { return static_cast<int>(relays.size()) + 1; }
};

struct Runner {
  m2::RunnerSearch s;
  Perm done;  // the labels performed in the current attempt
  double speed;
  int last = -1;
};

struct Report {
  long due;
  int guardian;
  int m4pi;
  bool right;
};

class Ring {
 public:
  explicit Ring(const RingConfig& c)
      : c_(c), rng_(c.seed), ref_(lexicographic(c.m)), hidden_(ref_.at(static_cast<std::size_t>(c.hidden))) {
    std::vector<int> labels(static_cast<std::size_t>(c.m));
    std::iota(labels.begin(), labels.end(), 0);
    std::shuffle(labels.begin(), labels.end(), rng_);
    for (int l : labels) g_.emplace_back(c.m, l);
    std::uniform_int_distribution<int> hops(3, 6);  // 2..5 relays
    for (int i = 0; i < c.m; ++i) {
      arcs_.push_back({i, (i + 1) % c.m, std::vector<std::optional<Msg>>(static_cast<std::size_t>(hops(rng_) - 1))});
      stats_.lag_bound += arcs_.back().hops();
    }
    std::uniform_int_distribution<int> nrunners(3, 8);
    std::uniform_real_distribution<double> speed(0.5, 1.0);
    runners_.resize(static_cast<std::size_t>(nrunners(rng_)));
    for (auto& r : runners_) r.speed = speed(rng_);
    prev_.assign(g_.size(), 0);
    reached_.push_back(0);
    first_seen_.push_back(0);
  }

  // Runs until every guardian is solved and then `settle` ticks more;
  // returns "" or what went wrong.
  std::string run(long max_ticks, long settle, bool with_runners = true) {
    long solved_at = -1;
    for (t_ = 0; t_ < max_ticks; ++t_) {
      transmit();
      deliver();
      if (!err_.empty()) return err_;
      if (with_runners) runners();
      reports();
      if (!err_.empty()) return err_;
      bool all = true;
      for (const auto& g : g_) all = all && g.solved();
      if (all && solved_at < 0) {
        solved_at = t_;
        stats_.ticks_to_solve = t_;
      }
      if (solved_at >= 0 && t_ - solved_at >= settle) break;
    }
    if (!with_runners) return "";
    if (solved_at < 0) return fail("not solved within " + std::to_string(max_ticks) + " ticks");
    for (const auto& g : g_)
      if (g.switches() != c_.hidden || !g.solved())
        return fail("guardian " + std::to_string(g.label()) + " ends at UPI " + std::to_string(g.switches()));
    // The candidates in order of first appearance: exactly 0, 1, ..., hidden.
    std::vector<long> expect(static_cast<std::size_t>(c_.hidden) + 1);
    std::iota(expect.begin(), expect.end(), 0L);
    if (first_seen_ != expect) return fail("candidates held are not 0.." + std::to_string(c_.hidden));
    if (tested_ != expect) return fail("candidates tested are not 0.." + std::to_string(c_.hidden));
    if (stats_.right_after_solved == 0) return fail("no runner performed the solved sequence");
    return "";
  }

  const RingStats& stats() const { return stats_; }
  long switches_of_first() const { return g_.front().switches(); }
  bool any_solved() const {
    return std::any_of(g_.begin(), g_.end(), [](const auto& g) { return g.solved(); });
  }

 private:
  std::string fail(const std::string& what) {
    if (err_.empty()) {
      std::ostringstream o;
      o << "m " << c_.m << " hidden UPI " << c_.hidden << " (" << str(hidden_) << ") loss " << c_.loss << " delay "
        << c_.max_delay << " seed " << c_.seed << ", tick " << t_ << ": " << what;
      err_ = o.str();
    }
    return err_;
  }

  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  void send(int arc, int node, const Msg& msg) {
    if (chance(c_.loss)) return;
    flight_.push_back({t_ + uniform(0, c_.max_delay), arc, node, msg});
  }

  void transmit() {
    for (int a = 0; a < static_cast<int>(arcs_.size()); ++a) {
      const auto& g = g_[static_cast<std::size_t>(arcs_[static_cast<std::size_t>(a)].from)];
      send(a, 0, {g.m4pi(), g.solved(), t_});
      const auto& relays = arcs_[static_cast<std::size_t>(a)].relays;
      for (std::size_t i = 0; i < relays.size(); ++i)
        if (relays[i]) send(a, static_cast<int>(i) + 1, *relays[i]);
    }
  }

  void deliver() {
    std::vector<InFlight> now, later;
    for (const auto& f : flight_) (f.due <= t_ ? now : later).push_back(f);
    flight_ = std::move(later);
    std::shuffle(now.begin(), now.end(), rng_);
    for (const auto& f : now) {
      auto& arc = arcs_[static_cast<std::size_t>(f.arc)];
      if (f.node < static_cast<int>(arc.relays.size())) {
        auto& held = arc.relays[static_cast<std::size_t>(f.node)];
        if (held && held->sent > f.msg.sent) ++stats_.stale_relay_updates;
        held = f.msg;
      } else {
        g_[static_cast<std::size_t>(arc.to)].on_ring(f.msg.m4pi, f.msg.solved);
        observe();
        if (!err_.empty()) return;
      }
    }
  }

  void runners() {
    std::vector<std::size_t> order(runners_.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), rng_);
    for (std::size_t i : order) {
      auto& r = runners_[i];
      if (!chance(r.speed)) continue;
      int gi = uniform(0, r.last < 0 ? c_.m - 1 : c_.m - 2);
      if (r.last >= 0 && gi >= r.last) ++gi;  // a guardian other than the last one visited
      r.last = gi;
      const auto& g = g_[static_cast<std::size_t>(gi)];
      const auto visit = r.s.at_guardian(g.m4pi(), g.cnd());
      r.done.resize(static_cast<std::size_t>(r.s.cnt));  // a restart forgets the attempt
      if (visit != m2::RunnerSearch::Visit::perform) continue;
      r.done.push_back(g.label());
      if (static_cast<int>(r.done.size()) < c_.m) {
        r.s.task_done();
        continue;
      }
      // A complete sequence: it must be exactly the candidate the guardians
      // are at, and candidates are tested in order, none after the hidden one.
      const long k = g.switches();
      if (r.done != ref_[static_cast<std::size_t>(k % static_cast<long>(ref_.size()))]) {
        fail("runner performed " + str(r.done) + " while the guardian is at UPI " + std::to_string(k));
        return;
      }
      if (tested_.empty() || tested_.back() < k) tested_.push_back(k);
      if (k < tested_.back()) {
        fail("candidate " + std::to_string(k) + " tested again after " + std::to_string(tested_.back()));
        return;
      }
      const bool right = r.done == hidden_;
      ++stats_.sequences;
      bool all_solved = true;
      for (const auto& gg : g_) all_solved = all_solved && gg.solved();
      if (all_solved) {
        if (!right) {
          fail("a wrong sequence after the search was solved");
          return;
        }
        ++stats_.right_after_solved;
      }
      reports_.push_back({t_ + uniform(0, c_.max_delay), gi, r.s.m4pi, right});
      r.s.verdict();
      r.done.clear();
    }
  }

  void reports() {
    std::vector<Report> later;
    for (const auto& rep : reports_) {
      if (rep.due > t_) {
        later.push_back(rep);
        continue;
      }
      if (g_[static_cast<std::size_t>(rep.guardian)].on_report(rep.m4pi, rep.right) ==
          m2::GuardianSearch::Outcome::ignored)
        ++stats_.stale_reports;
      observe();
      if (!err_.empty()) return;
    }
    reports_ = std::move(later);
  }

  // The invariants, after every event that can change a guardian.
  void observe() {
    long lo = g_.front().switches(), hi = lo;
    for (std::size_t i = 0; i < g_.size(); ++i) {
      const auto& g = g_[i];
      const long s = g.switches();
      lo = std::min(lo, s);
      hi = std::max(hi, s);
      if (s == prev_[i]) continue;
      if (s != prev_[i] + 1) {
        fail("guardian " + std::to_string(g.label()) + " jumped from " + std::to_string(prev_[i]) + " to " +
             std::to_string(s));
        return;
      }
      prev_[i] = s;
      if (s > c_.hidden) {
        fail("guardian " + std::to_string(g.label()) + " visited UPI " + std::to_string(s) + " after the hidden one");
        return;
      }
      const Perm& cand = ref_[static_cast<std::size_t>(s)];
      if (g.upi() != s || g.m4pi() != s % 4 || g.cnd() != index_of(cand, g.label())) {
        fail("guardian " + std::to_string(g.label()) + " at switch " + std::to_string(s) + " has UPI " +
             std::to_string(g.upi()) + ", M4PI " + std::to_string(g.m4pi()) + ", CND " + std::to_string(g.cnd()));
        return;
      }
      if (s > first_seen_.back()) {
        first_seen_.push_back(s);
        reached_.push_back(t_);
      }
      if (s == first_seen_.back()) {
        bool all = true;
        for (const auto& gg : g_) all = all && gg.switches() == s;
        if (all) stats_.max_lag = std::max(stats_.max_lag, static_cast<int>(t_ - reached_.back()));
      }
    }
    if (hi - lo > 1) fail("guardians " + std::to_string(hi - lo) + " switches apart");
  }

  RingConfig c_;
  std::mt19937 rng_;
  std::vector<Perm> ref_;
  Perm hidden_;
  std::vector<m2::GuardianSearch> g_;  // by ring position
  std::vector<Arc> arcs_;
  std::vector<Runner> runners_;
  std::vector<InFlight> flight_;
  std::vector<Report> reports_;
  std::vector<long> prev_, first_seen_, reached_, tested_;
  RingStats stats_;
  std::string err_;
  long t_ = 0;
};

constexpr long kMaxTicks = 200000;
constexpr long kSettle = 200;

}  // namespace

TEST(Mark2SearchRing, VisitsTheCandidatesInOrderAndStopsAtTheHiddenOne) {
  const auto start = std::chrono::steady_clock::now();
  int scenarios = 0;
  long stale_relay = 0, stale_reports = 0, sequences = 0;
  for (int m : {3, 4})
    for (int hidden = 0; hidden < m2::factorial(m); ++hidden)
      for (double loss : {0.0, 0.2, 0.5})
        for (int delay : {0, 3})
          for (std::uint32_t seed = 1; seed <= 3; ++seed) {
            const RingConfig c{m, hidden, loss, delay, seed * 7919u + static_cast<std::uint32_t>(hidden)};
            Ring ring(c);
            ASSERT_EQ(ring.run(kMaxTicks, kSettle), "");
            const auto& s = ring.stats();
            if (loss == 0.0 && delay == 0) {
              EXPECT_LE(s.max_lag, s.lag_bound) << "m " << m << " hidden " << hidden << " seed " << c.seed;
            }
            stale_relay += s.stale_relay_updates;
            stale_reports += s.stale_reports;
            sequences += s.sequences;
            ++scenarios;
          }
  EXPECT_EQ(scenarios, (6 + 24) * 3 * 2 * 3);
  // The stress was real: relays heard old values after new ones, and
  // guardians were sent reports they had to ignore.
  EXPECT_GT(stale_relay, 1000);
  EXPECT_GT(stale_reports, 1000);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ ring ] " << scenarios << " scenarios, " << sequences << " sequences, " << stale_relay
            << " stale relay updates, " << stale_reports << " ignored reports, " << s << " s\n";
}

TEST(Mark2SearchRing, WithoutReportsNobodyEverSwitches) {
  for (double loss : {0.0, 0.5}) {
    Ring ring({4, 23, loss, 3, 42});
    ASSERT_EQ(ring.run(2000, 0, /*with_runners=*/false), "");
    EXPECT_EQ(ring.switches_of_first(), 0);
    EXPECT_FALSE(ring.any_solved());
  }
}
