#pragma once
// The results of a lab run, in the formats of simulated runs so that the same
// scripts read both (docs/batches.md, scripts/plot-results.py):
//  - the results document (like `tsswarm run`'s JSON): a "task_sequencing"
//    block with exactly the keys of apps/tsswarm's task_sequencing_json;
//  - optionally one "run" record appended to a JSON-lines results file of the
//    `tsswarm batch` format (header record first), which
//    `plot-results.py rtd` plots.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tsswarm/experiment/sequencing_experiment.hpp"

namespace tsswarm::coordinator {

struct Config;

// The "task_sequencing" block of a Mark I run. `success` = target reached.
// `variant`: "mark1" or "mark2" (the configuration's experiment.type).
nlohmann::json task_sequencing_json(const experiment::SequencingExperiment& e, const std::string& variant);

// Appends `run` (a results document's summary) to the batch-format file
// `path`, writing the header first if the file is new. The run index is the
// number of run records already there. Throws std::runtime_error naming the
// file if it is not a results file of this format. Returns the run index.
int append_batch_record(const std::filesystem::path& path, const Config& c, const nlohmann::json& results);

// Writes `j` indented. Throws std::runtime_error naming the file.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& j);

}  // namespace tsswarm::coordinator
