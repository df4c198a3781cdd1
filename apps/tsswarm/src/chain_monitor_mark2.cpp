// The Mark II part of the chain monitor (chain_monitor.hpp): the election,
// the labels and the search, checked at every step.
#include <algorithm>
#include <array>
#include <cstdio>

#include "tsswarm/app/chain_monitor.hpp"
#include "tsswarm/controller/mark2_search.hpp"

namespace tsswarm::app {

using controller::Role;
using Phase = controller::Mark1Controller::Mark2Phase;

bool ChainMonitor::after_step_mark2(double t, std::string& what) {
  int leaders = 0, searching = 0, guardians = 0;
  std::array<int, controller::mark2::kMaxTasks> label_count{};
  long min_sw = 0, max_sw = 0;
  bool first = true, dup_label = false, any_past_election = false;
  for (const auto* c : robots_) {
    if (!c || c->role() != Role::guardian) continue;
    ++guardians;
    if (c->mark2_leader()) ++leaders;
    if (c->mark2_phase() != Phase::election) any_past_election = true;
    const int lb = c->mark2_label();
    if (lb >= 0 && lb < controller::mark2::kMaxTasks && ++label_count[static_cast<std::size_t>(lb)] > 1)
      dup_label = true;
    if (c->mark2_phase() == Phase::search) {
      ++searching;
      const long s = c->mark2_switches();
      min_sw = first ? s : std::min(min_sw, s);
      max_sw = first ? s : std::max(max_sw, s);
      first = false;
      if (c->mark2_solved() && !mk2_.solved_s) mk2_.solved_s = t;
    }
  }
  if (any_past_election && !mk2_.loop_closed_s) {
    mk2_.loop_closed_s = t;
    chain_complete_s_ = t;
    mk2_.branch_sizes = branch_sizes();
  }
  if (searching == m_ && guardians == m_ && !mk2_.labelled_s) mk2_.labelled_s = t;
  if (searching > 0) mk2_.candidates_tested = std::max(mk2_.candidates_tested, static_cast<int>(max_sw) + 1);
  // Agreement: guardians that search and are on different candidates.
  const bool split = searching > 0 && max_sw - min_sw > 1;
  const bool disagree = searching > 0 && max_sw != min_sw;
  bool slow = false;
  if (disagree) {
    if (!disagree_since_) disagree_since_ = t;
    mk2_.longest_disagreement_s = std::max(mk2_.longest_disagreement_s, t - *disagree_since_);
    slow = t - *disagree_since_ > kAgreementBoundS;
  } else {
    disagree_since_.reset();
  }
  const bool two_leaders = leaders > 1;
  inv_.two_leaders_steps += two_leaders;
  inv_.duplicate_label_steps += dup_label;
  inv_.candidate_split_steps += split;
  inv_.slow_agreement_steps += slow;
  if (two_leaders) what = std::to_string(leaders) + " guardians elected";
  else if (dup_label) what = "two guardians with the same label";
  else if (split) what = "guardians " + std::to_string(max_sw - min_sw) + " switches apart";
  else if (slow) what = "guardians disagree on the candidate for more than the bound";
  return two_leaders || dup_label || split || slow;
}

// Links (and the tail) of each branch, by branch tag, in tag order.
std::vector<int> ChainMonitor::branch_sizes() const {
  std::array<int, 8> n{};
  for (const auto* c : robots_)
    if (c && (c->role() == Role::link || c->role() == Role::tail))
      ++n[static_cast<std::size_t>(std::clamp(c->branch(), 0, 7))];
  std::vector<int> out;
  for (const auto* c : robots_)  // one entry per guardian's branch
    if (c && c->role() == Role::guardian) out.push_back(n[static_cast<std::size_t>(std::clamp(c->branch(), 0, 7))]);
  std::sort(out.begin(), out.end());
  return out;
}

// The hidden sequence as a candidate of the guardians' labels: its UPI.
int ChainMonitor::hidden_upi() const {
  std::vector<int> labels;
  for (const auto col : hidden_) {
    int lb = -1;
    for (const auto* c : robots_)
      if (c && c->role() == Role::guardian && c->task_colour() == col) lb = c->mark2_label();
    if (lb < 0) return -1;
    labels.push_back(lb);
  }
  const int n = controller::mark2::factorial(m_);
  for (int upi = 0; upi < n; ++upi) {
    const auto cand = controller::mark2::candidate(m_, upi);
    if (std::equal(labels.begin(), labels.end(), cand.begin())) return upi;
  }
  return -1;
}

}  // namespace tsswarm::app
