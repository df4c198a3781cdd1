#pragma once
// The chain monitor: watches a Mark I run step by step through the robots'
// own state (roles, branches, CND/CONF) and reports when the chain linked
// every guardian, how many robots it holds, why a run failed, and the
// invariants of thesis §3.3 checked at every step:
//   - at most one tail per branch under construction,
//   - one guardian per task,
//   - a guardian with CONF = 1 never contradicts the hidden sequence (its CND
//     is its task's position in the sequence).
// Mark II runs (thesis §4.1) add, at every step: at most one leader; labels
// unique; guardians of the search never more than one switch apart, and all
// on the same candidate again within kAgreementBoundS of a switch. It also
// records when the loop closed, when the labels were done, when the search
// ended, the candidates tested and the branch sizes (Fig 4.9, 4.10).
#include <span>
#include <string>
#include <vector>

#include "tsswarm/app/run_monitor.hpp"
#include "tsswarm/controller/mark1_controller.hpp"

namespace tsswarm::app {

class ChainMonitor final : public RunMonitor {
 public:
  // `robots`: every robot's controller, by robot index (must outlive the
  // monitor). `hidden`: the correct sequence as task colours.
  ChainMonitor(int m, std::span<const controller::Mark1Controller* const> robots, std::vector<hal::Colour> hidden);
  void after_step(const sim::World& w) override;
  void fill(const sim::World& w, TaskSequencingReport& report) const override;

  const ChainInvariants& invariants() const { return inv_; }
  // Guardians present now, and the most branches ever established.
  int guardians() const { return guardians_; }
  int branches_established() const { return max_branches_; }
  std::optional<double> chain_complete_s() const { return chain_complete_s_; }
  const Mark2Report& mark2() const { return mk2_; }

  // A switch travels round the loop one member per step, in a few seconds
  // even with 20 % loss; a minute is far beyond that.
  static constexpr double kAgreementBoundS = 60.0;

 private:
  bool after_step_mark2(double t, std::string& what);
  std::vector<int> branch_sizes() const;
  int hidden_upi() const;

  int m_;
  std::vector<const controller::Mark1Controller*> robots_;
  std::vector<hal::Colour> hidden_;
  ChainInvariants inv_;
  int guardians_ = 0;
  int max_branches_ = 0;
  std::optional<double> chain_complete_s_;
  bool is_mark2_ = false;
  Mark2Report mk2_;
  std::optional<double> disagree_since_;
};

}  // namespace tsswarm::app
