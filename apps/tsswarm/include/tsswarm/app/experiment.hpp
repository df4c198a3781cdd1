#pragma once
// One experiment as the tsswarm tool runs it: the world, how long to run it,
// the robots' behaviour, and where the outputs go. Filled from an experiment
// file (experiment_file.hpp) and command-line overrides (overrides.hpp).
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>

#include "tsswarm/controller/mark1_params.hpp"
#include "tsswarm/controller/random_walk.hpp"
#include "tsswarm/experiment/sequencing_params.hpp"
#include "tsswarm/sim/world_config.hpp"

namespace tsswarm::app {

struct OutputOptions {
  std::filesystem::path dir = "out";  // default location of both outputs
  std::filesystem::path snapshot_png;  // empty = dir / "<name>-seed<seed>.png"
  std::filesystem::path results_json;  // empty = dir / "<name>-seed<seed>.json"
  bool quiet = false;                  // no progress line, no summary
};

struct Experiment {
  sim::WorldConfig world;
  double duration_s = 60.0;  // simulated time, s; the time cap of a TAM experiment
  std::string controller_type = "random_walk";  // "random_walk" or "mark1"
  controller::RandomWalkParams walk;
  // The Mark I controller's tuning (the [mark1] table, whose keys come with
  // the controller). `tasks` is not a key: the runner sets it to the number
  // of TAMs.
  controller::Mark1Params mark1;
  // The [experiment] table: the TAM experiment run alongside the robots.
  std::string experiment_variant = "none";  // "none" (TAMs only show their colours) or "mark1"
  experiment::SequencingParams sequencing;  // task_duration_s, target_sequences
  std::string name = "experiment";
  OutputOptions output;

  // Where the experiment came from (the file's path as given), for messages.
  std::string source;
  // Where each key that was set came from: dotted key (e.g. "rab.range_m",
  // "ground.patch[1].radius_m", "tam_colours[2]") -> "FILE:LINE:COLUMN" or
  // the command-line option ("--robots 0"). Keys left at their default are
  // absent.
  std::map<std::string, std::string> origins;
};

// Number of 100 ms steps the experiment runs (duration rounded up to a step).
std::uint64_t step_count(const Experiment& e);
// The number of TAMs the world gets (arena.tams, -1 resolved to sides / 2):
// the number of tasks m of a task-sequencing experiment.
int tam_count(const Experiment& e);
// The output paths after applying the defaults.
std::filesystem::path snapshot_path(const Experiment& e);
std::filesystem::path results_path(const Experiment& e);

// An experiment that cannot be run as configured. what() is
// "WHERE: KEY: MESSAGE" (or "WHERE: MESSAGE" when no key is involved), where
// WHERE is "FILE:LINE:COLUMN", "FILE" or a command-line option.
class ExperimentError : public std::runtime_error {
 public:
  ExperimentError(std::string where, std::string key, const std::string& message);
  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }
  // The line in the experiment file, 0 if the error has none.
  int line() const;

 private:
  std::string where_, key_, message_;
};

}  // namespace tsswarm::app
