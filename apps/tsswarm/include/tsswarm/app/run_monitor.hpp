#pragma once
// Something that watches a run step by step and adds what it saw to the
// task-sequencing report: the hook for the chain monitor (when the chain
// linked every guardian, how many robots it holds, why a run failed).
// runner.cpp's make_run_monitor() builds it; nullptr = no monitor.
#include "tsswarm/app/task_sequencing_report.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

class RunMonitor {
 public:
  virtual ~RunMonitor() = default;
  // After every step: the world step, then the TAM experiment's.
  virtual void after_step(const sim::World& w) = 0;
  // Once, at the end of the run: sets chain_complete_s, chain_members and
  // failure_cause (the rest of `report` is already filled).
  virtual void fill(const sim::World& w, TaskSequencingReport& report) const = 0;
};

}  // namespace tsswarm::app
