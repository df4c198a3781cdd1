#pragma once
// The TAM experiment of one simulated run (experiment.variant), bound to its
// world: builds the experiment, attaches it through a SimTamBinding, steps
// it after every world step and reports its outcome.
#include <memory>

#include "tsswarm/app/experiment.hpp"
#include "tsswarm/app/sim_tam_binding.hpp"
#include "tsswarm/app/task_sequencing_report.hpp"
#include "tsswarm/experiment/sequencing_experiment.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

class TamExperimentRun {
 public:
  // nullptr for experiment.variant = "none". The world must outlive the run.
  // Initialises the experiment (TAM colours, hidden sequence) from the seed.
  static std::unique_ptr<TamExperimentRun> create(sim::World& w, const Experiment& e);

  // After each World::step().
  void step() { binding_.step(); }
  bool finished() const { return exp_->finished(); }
  const experiment::SequencingRecord& record() const { return exp_->record(); }
  // The outcome so far (chain fields left empty).
  TaskSequencingReport report() const;

 private:
  TamExperimentRun(sim::World& w, const Experiment& e);

  SimTamBinding binding_;
  std::string variant_;
  std::unique_ptr<experiment::SequencingExperiment> exp_;  // Mark1Experiment or Mark2Experiment
};

}  // namespace tsswarm::app
