#pragma once
// Reading an experiment file (TOML, docs/experiment-file.md) and checking the
// resulting experiment. Every problem is an ExperimentError naming the key and
// the place (FILE:LINE:COLUMN) it was set.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "tsswarm/app/experiment.hpp"
#include "tsswarm/sim/config_error.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

// Parses the file. Rejects malformed TOML, unknown keys and tables, values of
// the wrong type and bad app-level values (duration, controller). The world's
// own values are checked by validate_experiment(), to be called once the
// command-line overrides are applied. `name` defaults to the file's stem.
Experiment parse_experiment_file(const std::filesystem::path& path);
// Same, from text; `source_name` stands for the file in messages.
Experiment parse_experiment_text(std::string_view toml_text, const std::string& source_name);

// Runs sim::validate on the world configuration; a ConfigError comes back as
// an ExperimentError located where its key was set. Then checks the keys that
// go together: controller.type = "mark1" needs experiment.variant = "mark1",
// which needs kMinSequencingTasks..kMaxSequencingTasks TAMs (and at most one
// per task colour) and no tam_colours (the experiment draws them).
void validate_experiment(const Experiment& e);

// The number of tasks m a task-sequencing experiment accepts (thesis: 3 or
// 4; the Mark I message fields allow up to 7).
inline constexpr int kMinSequencingTasks = 3;
inline constexpr int kMaxSequencingTasks = 7;

// Builds the world (the robots are placed here: too many for the arena is an
// ExperimentError on swarm.robots).
std::unique_ptr<sim::World> build_world(const Experiment& e);

// The ExperimentError for a ConfigError: located at the key's origin (or the
// nearest enclosing key that has one), or at the file with a note that the
// value is a default.
ExperimentError locate(const Experiment& e, const sim::ConfigError& err);

}  // namespace tsswarm::app
