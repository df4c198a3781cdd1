#pragma once
// Grid files (TOML, docs/batches.md): a base experiment file and a list of
// points, each a set of --set-style overrides of the base, run as one batch
// per point by `tsswarm grid`.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "tsswarm/app/batch.hpp"
#include "tsswarm/app/batch_summary.hpp"
#include "tsswarm/app/experiment.hpp"
#include "tsswarm/app/overrides.hpp"

namespace tsswarm::app {

struct GridPoint {
  std::string name;                   // names DIR/<name>.jsonl
  std::optional<int> setting;         // the thesis's setting index (0..4)
  std::optional<std::uint64_t> runs;  // runs of this point (default: the grid's)
  std::vector<Override> overrides;    // applied to the base, in order
  std::string where;                  // "FILE:LINE:COLUMN" of the [[point]]
};

struct GridSpec {
  std::filesystem::path file;  // the grid file
  std::filesystem::path base;  // the base experiment file, resolved against the grid file's folder
  std::string name;            // default: the grid file's stem
  std::optional<std::uint64_t> runs;
  std::optional<std::uint64_t> seed;
  std::vector<GridPoint> points;
};

inline constexpr std::uint64_t kDefaultGridRuns = 30;  // as in the thesis

// Parses a grid file. Throws ExperimentError ("FILE:LINE:COLUMN: KEY:
// MESSAGE") for malformed TOML, unknown keys, wrong types, duplicate or
// unusable point names and malformed overrides. The base file is not read.
GridSpec parse_grid_file(const std::filesystem::path& path);
// Same, from text; relative base paths are resolved against `dir`.
GridSpec parse_grid_text(std::string_view toml_text, const std::string& source_name, const std::filesystem::path& dir);

// The point's experiment: the base file with the point's overrides, checked
// (validate_experiment). Throws ExperimentError.
Experiment point_experiment(const GridSpec& grid, const GridPoint& point);

struct GridPointResult {
  std::string name;
  std::optional<int> setting;
  int robots = 0;
  double arena_side_m = 0;
  double duration_s = 0;
  std::filesystem::path results;
  BatchSummary summary;
  bool interrupted = false;
};

struct GridOptions {
  std::optional<std::uint64_t> runs;  // --runs: overrides every point's runs
  std::optional<std::uint64_t> seed;  // --seed: overrides the grid's seed
  unsigned jobs = 0;
  std::filesystem::path out_dir;      // empty = out/<grid name>
  std::vector<std::string> only;      // point names to run (empty = all)
  std::ostream* progress = nullptr;
  bool progress_tty = false;
  const std::atomic<bool>* cancel = nullptr;
  // After each point's batch (for the one-line summary).
  std::function<void(const GridPointResult&, const BatchOutcome&)> on_point;
};

// The folder the grid writes to: options.out_dir or out/<grid name>.
std::filesystem::path grid_out_dir(const GridSpec& grid, const GridOptions& options);

// Runs a batch per point (in file order) into DIR/<point>.jsonl. Every
// point's experiment is checked before the first run. Stops after an
// interrupted point. Throws ExperimentError for an unknown --only name.
std::vector<GridPointResult> run_grid(const GridSpec& grid, const GridOptions& options);

// "s0-n20: setting 0, 20 robots, side 0.900 m, cap 2400 s: 30 runs, 27
// successes, S_TC 0.900; median time to 1/5/10 sequences ... s; median chain
// members 9.0" (medians as in the --json summary: RTD 50 % marks).
std::string grid_point_line(const GridPointResult& r);
// The table of every point, one row each.
void print_grid_table(std::ostream& out, const std::vector<GridPointResult>& results);

}  // namespace tsswarm::app
