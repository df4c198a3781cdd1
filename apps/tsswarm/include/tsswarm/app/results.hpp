#pragma once
// The results of a run: a JSON document (written next to the snapshot) and a
// human-readable summary printed from it.
#include <filesystem>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "tsswarm/app/experiment.hpp"
#include "tsswarm/app/task_sequencing_report.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

// Everything about the finished run: config echo, seed, steps, simulated and
// wall time, real-time factor, robot-steps/s, the world's counters, final
// poses, TAM states and the state hash. `wall_s` is the wall time of the
// stepping loop, measured by the caller. A run with a TAM experiment also
// gets the "task_sequencing" block (task_sequencing_json), absent otherwise.
nlohmann::json results_json(const Experiment& e, const sim::World& w, double wall_s,
                            const std::optional<TaskSequencingReport>& sequencing = std::nullopt);

// {"variant", "m", "hidden_sequence" (colour names in order), "sequences",
//  "sequence_times_s", "time_to_1_s", "time_to_5_s", "time_to_10_s" (null if
//  not reached), "target_sequences", "task_duration_s", "tasks_right",
//  "tasks_wrong", "tasks_abandoned", "success", "chain_complete_s",
//  "chain_members", "failure_cause" (null until the chain monitor sets them)}
nlohmann::json task_sequencing_json(const TaskSequencingReport& r);

// "0x" + 16 lower-case hex digits.
std::string hash_hex(std::uint64_t h);

// Writes `j` (indented). Throws std::runtime_error if the file cannot be written.
void write_results(const std::filesystem::path& path, const nlohmann::json& j);

// A few lines for the terminal, from a results_json() document (with the
// times of the 1st, 5th and 10th correct sequences and the hidden sequence
// when it has a "task_sequencing" block).
void print_summary(std::ostream& out, const nlohmann::json& results);

}  // namespace tsswarm::app
