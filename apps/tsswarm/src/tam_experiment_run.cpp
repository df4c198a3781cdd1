#include "tsswarm/app/tam_experiment_run.hpp"

#include <stdexcept>

#include "tsswarm/experiment/mark1_experiment.hpp"
#include "tsswarm/experiment/mark2_experiment.hpp"

namespace tsswarm::app {

std::unique_ptr<TamExperimentRun> TamExperimentRun::create(sim::World& w, const Experiment& e) {
  if (e.experiment_variant == "none") return nullptr;
  if (e.experiment_variant != "mark1" && e.experiment_variant != "mark2")
    throw std::logic_error("unknown experiment variant \"" + e.experiment_variant + "\"");
  return std::unique_ptr<TamExperimentRun>(new TamExperimentRun(w, e));
}

TamExperimentRun::TamExperimentRun(sim::World& w, const Experiment& e)
    : binding_(w),
      variant_(e.experiment_variant),
      exp_(e.experiment_variant == "mark2"
               ? std::unique_ptr<experiment::SequencingExperiment>(
                     std::make_unique<experiment::Mark2Experiment>(binding_, e.sequencing))
               : std::make_unique<experiment::Mark1Experiment>(binding_, e.sequencing)) {
  binding_.attach(*exp_, e.world.seed);
}

TaskSequencingReport TamExperimentRun::report() const {
  const auto& r = exp_->record();
  TaskSequencingReport out;
  out.variant = variant_;
  out.m = exp_->tasks();
  out.hidden_sequence = r.hidden_colours;
  out.sequence_times_s = r.sequence_times_s;
  out.target_sequences = exp_->params().target_sequences;
  out.task_duration_s = exp_->params().task_duration_s;
  out.tasks_right = r.tasks_right;
  out.tasks_wrong = r.tasks_wrong;
  out.tasks_abandoned = r.tasks_abandoned;
  out.success = exp_->finished();
  return out;
}

}  // namespace tsswarm::app
