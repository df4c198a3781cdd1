#include "tsswarm/app/chain_monitor.hpp"

#include <algorithm>
#include <array>
#include <cstdio>

namespace tsswarm::app {

using controller::Role;

ChainMonitor::ChainMonitor(int m, std::span<const controller::Mark1Controller* const> robots,
                           std::vector<hal::Colour> hidden)
    : m_(m), robots_(robots.begin(), robots.end()), hidden_(std::move(hidden)) {
  for (const auto* c : robots_)
    if (c && c->variant() == controller::Variant::mark2) is_mark2_ = true;
  mk2_.agreement_bound_s = kAgreementBoundS;
}

void ChainMonitor::after_step(const sim::World& w) {
  const double t = w.time_s();
  std::array<int, 8> tails_in_branch{};
  std::array<int, hal::kColourCount> guardians_of{};
  bool two_tails = false, two_guardians = false, contradiction = false;
  std::string what;
  guardians_ = 0;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const auto* c = robots_[i];
    if (!c) continue;
    const Role r = c->role();
    const bool tail = r == Role::tail || (r == Role::guardian && c->acting_as_tail());
    if (tail) {
      const int b = std::clamp(c->branch(), 0, 7);
      if (++tails_in_branch[static_cast<std::size_t>(b)] > 1 && !two_tails) {
        two_tails = true;
        what = "two tails in branch " + std::to_string(b);
      }
    }
    if (r != Role::guardian) continue;
    ++guardians_;
    const auto col = c->task_colour();
    if (++guardians_of[static_cast<std::size_t>(col)] > 1 && !two_guardians) {
      two_guardians = true;
      what = std::string("two guardians of the ") + std::string(hal::colour_name(col)) + " task";
    }
    if (is_mark2_) continue;  // Mark II: after_step_mark2
    if (c->established())  // closed branch BRN - 1: BRN branches are established
      max_branches_ = std::max(max_branches_, c->branch());
    if (c->chain_complete() && !chain_complete_s_) chain_complete_s_ = t;
    if (c->confident()) {
      const auto it = std::find(hidden_.begin(), hidden_.end(), col);
      const int pos = it == hidden_.end() ? -1 : static_cast<int>(it - hidden_.begin());
      if (pos != c->condition() && !contradiction) {
        contradiction = true;
        what = "confident guardian of " + std::string(hal::colour_name(col)) + " says CND " +
               std::to_string(c->condition()) + ", the task is number " + std::to_string(pos + 1);
      }
    }
  }
  const bool mk2_violation = is_mark2_ && after_step_mark2(t, what);
  ++inv_.steps_checked;
  inv_.two_tails_steps += two_tails;
  inv_.two_guardians_steps += two_guardians;
  inv_.contradicting_steps += contradiction;
  if ((two_tails || two_guardians || contradiction || mk2_violation) && inv_.first_violation.empty()) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "t = %.1f s: ", t);
    inv_.first_violation = buf + what;
  }
}

void ChainMonitor::fill(const sim::World& w, TaskSequencingReport& report) const {
  (void)w;
  int members = 0;
  for (const auto* c : robots_)
    if (c && c->role() != Role::runner) ++members;
  report.chain_members = members;
  report.chain_complete_s = chain_complete_s_;
  report.invariants = inv_;
  if (is_mark2_) {
    Mark2Report r = mk2_;
    if (r.branch_sizes.empty()) r.branch_sizes = branch_sizes();
    for (const auto* c : robots_)
      if (c) r.branch_contacts += c->branch_contacts();
    for (const auto* c : robots_)
      if (c && c->role() == Role::guardian && c->mark2_leader()) r.final_upi = c->mark2_upi();
    r.hidden_upi = hidden_upi();
    report.mark2 = r;
  }
  if (report.success) return;
  char buf[200];
  if (is_mark2_ && guardians_ >= m_ && !mk2_.labelled_s) {
    int reached = 0;
    for (const auto* c : robots_)
      if (c && c->role() == Role::guardian && c->established()) ++reached;
    if (!mk2_.loop_closed_s)
      std::snprintf(buf, sizeof buf, "loop not closed: %d of %d guardians reached by a branch; %d branch contacts",
                    reached, m_, report.mark2->branch_contacts);
    else
      std::snprintf(buf, sizeof buf, "loop closed at %.0f s but the labelling did not finish (fewer guardians on the loop than tasks?)",
                    *mk2_.loop_closed_s);
  } else if (is_mark2_ && guardians_ >= m_ && report.sequences() == 0) {
    std::snprintf(buf, sizeof buf, "loop closed at %.0f s, labelled at %.0f s; %d candidates tested, no correct sequence before the cap",
                  mk2_.loop_closed_s.value_or(-1), *mk2_.labelled_s, mk2_.candidates_tested);
  } else if (guardians_ < m_) {
    std::snprintf(buf, sizeof buf, "no chain: only %d of %d tasks have a guardian", guardians_, m_);
  } else if (!chain_complete_s_) {
    std::snprintf(buf, sizeof buf, "chain not complete: %d of %d branches established", max_branches_, m_ - 1);
  } else if (report.sequences() == 0) {
    std::snprintf(buf, sizeof buf, "chain complete at %.0f s but no correct sequence before the cap",
                  *chain_complete_s_);
  } else {
    std::snprintf(buf, sizeof buf, "chain complete at %.0f s but only %d of %d sequences before the cap",
                  *chain_complete_s_, report.sequences(), report.target_sequences);
  }
  report.failure_cause = std::string(buf);
  if (!inv_.ok()) *report.failure_cause += "; invariant violated (" + inv_.first_violation + ")";
}

}  // namespace tsswarm::app
