#include "tsswarm/app/tam_experiment_run.hpp"

#include <stdexcept>

namespace tsswarm::app {

std::unique_ptr<TamExperimentRun> TamExperimentRun::create(sim::World& w, const Experiment& e) {
  if (e.experiment_variant == "none") return nullptr;
  if (e.experiment_variant != "mark1")
    throw std::logic_error("unknown experiment variant \"" + e.experiment_variant + "\"");
  return std::unique_ptr<TamExperimentRun>(new TamExperimentRun(w, e));
}

TamExperimentRun::TamExperimentRun(sim::World& w, const Experiment& e)
    : binding_(w),
      variant_(e.experiment_variant),
      mark1_(std::make_unique<experiment::Mark1Experiment>(binding_, e.sequencing)) {
  binding_.attach(*mark1_, e.world.seed);
}

TaskSequencingReport TamExperimentRun::report() const {
  const auto& r = mark1_->record();
  TaskSequencingReport out;
  out.variant = variant_;
  out.m = mark1_->tasks();
  out.hidden_sequence = r.hidden_colours;
  out.sequence_times_s = r.sequence_times_s;
  out.target_sequences = mark1_->params().target_sequences;
  out.task_duration_s = mark1_->params().task_duration_s;
  out.tasks_right = r.tasks_right;
  out.tasks_wrong = r.tasks_wrong;
  out.tasks_abandoned = r.tasks_abandoned;
  out.success = mark1_->finished();
  return out;
}

}  // namespace tsswarm::app
