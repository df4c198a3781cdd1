#pragma once
// Running an experiment end to end: check it, build the world, attach the
// controllers and the TAM experiment (experiment.variant), step it for the
// experiment's duration (with the progress line) or until the TAM experiment
// is finished, then write the results JSON and the snapshot PNG.
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "tsswarm/app/experiment.hpp"
#include "tsswarm/app/task_sequencing_report.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

struct RunOutcome {
  nlohmann::json results;
  std::filesystem::path results_file, snapshot_file;
  // The TAM experiment's outcome (also in results["task_sequencing"]);
  // empty for experiment.variant = "none".
  std::optional<TaskSequencingReport> task_sequencing;
};

// How run_experiment is driven by its caller (tsswarm run, tsswarm batch).
struct RunOptions {
  // Write the results JSON and the snapshot PNG (tsswarm batch keeps only the
  // results record it is returned).
  bool write_outputs = true;
  // Called after every step with the world (e.g. to add a movie frame),
  // after the TAM experiment has handled that step.
  std::function<void(const sim::World&)> on_step;
};

// Checks the output paths (ExperimentError: the snapshot must be a .png) and
// creates their directories (std::runtime_error if that fails).
void prepare_outputs(const Experiment& e);

// Throws ExperimentError for a configuration the world rejects and
// std::runtime_error for I/O failures. Progress goes to `progress_out`
// unless e.output.quiet.
RunOutcome run_experiment(const Experiment& e, std::ostream& progress_out, bool progress_tty,
                          const RunOptions& options = {});

}  // namespace tsswarm::app
