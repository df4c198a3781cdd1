#pragma once
// Batches: K independent runs of one experiment, seeds derived from a batch
// seed S (run i gets hal::derive_seed(S, i)), run in parallel, one result
// record per run appended to a results file (JSON lines or CSV) as soon as the
// run finishes. The file is resumable: rerunning the same batch skips the run
// indices already recorded. docs/batches.md describes the formats.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "tsswarm/app/experiment.hpp"

namespace tsswarm::app {

// One run of a batch, as written to the results file. The task-sequencing
// fields come from the run's "task_sequencing" results block; a run without
// that block (e.g. the random walk) has them null, success false and
// failure_cause "no task-sequencing block".
struct RunRecord {
  std::uint64_t run = 0;   // index in the batch, 0..K-1
  std::uint64_t seed = 0;  // hal::derive_seed(batch seed, run)
  int robots = 0;
  double arena_side_m = 0;
  std::optional<std::string> variant;  // "mark1", ...
  std::optional<int> m;                // tasks in the sequence
  bool success = false;
  std::optional<int> sequences;
  std::optional<double> time_to_1_s, time_to_5_s, time_to_10_s;
  std::optional<double> chain_complete_s;
  std::optional<int> chain_members;
  std::optional<std::string> failure_cause;
  double simulated_time_s = 0;
  double wall_time_s = 0;
  std::string state_hash;           // the world's final state hash
  std::optional<std::string> point;  // grid point name (tsswarm grid)
  std::optional<int> setting;        // grid point setting index (tsswarm grid)
  // Mark II runs (the results' task_sequencing.mark2 block; JSON lines only,
  // not in CSV): labels done, candidates tested, links per branch when the
  // loop closed, tails that touched another branch. chain_complete_s is the
  // time the loop closed.
  std::optional<double> labelled_s;
  std::optional<int> candidates_tested;
  std::optional<std::vector<int>> branch_sizes;
  std::optional<int> branch_contacts;

  // Time to `n` sequences for n = 1, 5, 10.
  const std::optional<double>& time_to(int n) const;
  bool operator==(const RunRecord&) const = default;
};

// The failure_cause of a run whose results have no task-sequencing block.
inline constexpr std::string_view kNoTaskSequencing = "no task-sequencing block";

// A results file that cannot be used (malformed, made by another batch).
class BatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The record of run `run` from its results_json() document. Never throws on a
// missing or mistyped task_sequencing field: that field is null.
RunRecord record_from_results(std::uint64_t run, const nlohmann::json& results);

// JSON line object ("kind": "run", fields in the order of csv_columns()) and
// back. record_from_json throws BatchError when a mandatory field (run, seed)
// is missing or mistyped.
nlohmann::ordered_json record_json(const RunRecord& r);
RunRecord record_from_json(const nlohmann::json& j);

// CSV: the column names, in order, and one row (no trailing newline).
std::span<const std::string_view> csv_columns();
std::string csv_header_line();
std::string csv_line(const RunRecord& r);
// Parses a row written by csv_line. Throws BatchError.
RunRecord record_from_csv(std::string_view line);

enum class ResultsFormat { jsonl, csv };
// .csv = CSV, anything else JSON lines.
ResultsFormat results_format(const std::filesystem::path& file);
// The CSV format keeps its header record in FILE + ".header.json".
std::filesystem::path csv_header_sidecar(const std::filesystem::path& csv_file);

// What identifies a batch: the resolved experiment (without swarm.seed, which
// each run gets from the batch seed, and swarm.threads, which does not change
// results) and the batch seed; for a grid point also its name and setting.
// The header record ("kind": "header") holds it, with config_hash, a hash of
// that identity.
nlohmann::json batch_header(const Experiment& e, std::uint64_t batch_seed, const std::optional<std::string>& point = {},
                            const std::optional<int>& setting = {});
// "" when `existing` (read from a results file) and `current` describe the
// same batch; otherwise a message naming the first differing key, e.g.
// "config.duration_s is 5 in the file, 7 here".
std::string header_mismatch(const nlohmann::json& existing, const nlohmann::json& current);

// What a results file holds.
struct ResultsFileContents {
  std::optional<nlohmann::json> header;
  std::vector<RunRecord> records;  // in file order, duplicates of an index dropped
  std::vector<std::string> warnings;
  std::uintmax_t valid_bytes = 0;  // length of the complete, valid lines
  bool had_csv_columns = false;    // CSV: the column-name line is present
};
// Reads a results file (JSONL or CSV by extension; a CSV's header comes from
// its sidecar). A missing or empty file gives an empty result. A last line
// that is incomplete (no newline, or not parseable: an interrupted write) is
// left out with a warning; a bad line before the last one is a BatchError.
ResultsFileContents read_results_file(const std::filesystem::path& file);

// tsswarm batch's progress line: "runs 3/10  successes 2  ETA 0:01:02".
// `done_here` runs took `elapsed_s` in this invocation (for the ETA; the
// other done runs were read from the file).
std::string batch_progress_line(std::uint64_t done, std::uint64_t total, std::uint64_t successes,
                                std::uint64_t done_here, double elapsed_s);

struct BatchOptions {
  std::uint64_t runs = 1;             // K
  std::uint64_t seed = 1;             // S
  unsigned jobs = 0;                  // parallel runs, 0 = std::thread::hardware_concurrency()
  std::filesystem::path results;      // JSONL or CSV
  std::optional<std::string> point;   // recorded in the header and every record (grids)
  std::optional<int> setting;
  std::string label;                  // progress line prefix ("" = none)
  std::ostream* progress = nullptr;   // progress lines and warnings (nullptr = none)
  bool progress_tty = false;          // one redrawn line instead of plain lines
  // Checked between runs and at every step: when it becomes true the runs in
  // flight are abandoned (not recorded) and run_batch returns.
  const std::atomic<bool>* cancel = nullptr;
  // Called (under the writer's lock) after each new record is written.
  std::function<void(const RunRecord&)> on_record;
};

struct BatchOutcome {
  std::vector<RunRecord> records;  // runs 0..K-1 that are in the file, sorted by index
  std::uint64_t reused = 0;        // read from an existing file
  std::uint64_t ran = 0;           // run now
  bool interrupted = false;        // cancelled before every run was recorded
  std::vector<std::string> warnings;
};

// The seed of run `run` of a batch with seed `batch_seed`.
std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t run);

// The experiment of run `run`: `base` with its seed set, one world thread,
// quiet.
Experiment run_experiment_for(const Experiment& base, std::uint64_t batch_seed, std::uint64_t run);

// Runs the batch. Throws ExperimentError (bad experiment: checked before any
// run), BatchError (results file of another batch, or malformed), or the first
// error a run threw (the other runs are then abandoned; records already
// written stay).
BatchOutcome run_batch(const Experiment& base, const BatchOptions& options);

// out/<name>-batch-<S>.jsonl under e.output.dir.
std::filesystem::path default_batch_results(const Experiment& e, std::uint64_t batch_seed);

}  // namespace tsswarm::app
