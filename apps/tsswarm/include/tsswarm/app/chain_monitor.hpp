#pragma once
// The chain monitor: watches a Mark I run step by step through the robots'
// own state (roles, branches, CND/CONF) and reports when the chain linked
// every guardian, how many robots it holds, why a run failed, and the
// invariants of thesis §3.3 checked at every step:
//   - at most one tail per branch under construction,
//   - one guardian per task,
//   - a guardian with CONF = 1 never contradicts the hidden sequence (its CND
//     is its task's position in the sequence).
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

 private:
  int m_;
  std::vector<const controller::Mark1Controller*> robots_;
  std::vector<hal::Colour> hidden_;
  ChainInvariants inv_;
  int guardians_ = 0;
  int max_branches_ = 0;
  std::optional<double> chain_complete_s_;
};

}  // namespace tsswarm::app
