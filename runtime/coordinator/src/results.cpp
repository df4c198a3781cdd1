#include "tsswarm/coordinator/results.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tsswarm/coordinator/config.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace tsswarm::coordinator {

nlohmann::json task_sequencing_json(const experiment::SequencingExperiment& e, const std::string& variant) {
  using nlohmann::json;
  const auto& r = e.record();
  const auto time_to = [&](int n) {
    return n <= r.sequences() ? json(r.sequence_times_s[static_cast<std::size_t>(n - 1)]) : json(nullptr);
  };
  json hidden = json::array();
  for (const auto c : r.hidden_colours) hidden.push_back(std::string(hal::colour_name(c)));
  return {{"variant", variant},
          {"m", e.tasks()},
          {"hidden_sequence", std::move(hidden)},
          {"sequences", r.sequences()},
          {"sequence_times_s", r.sequence_times_s},
          {"time_to_1_s", time_to(1)},
          {"time_to_5_s", time_to(5)},
          {"time_to_10_s", time_to(10)},
          {"target_sequences", e.params().target_sequences},
          {"task_duration_s", e.params().task_duration_s},
          {"tasks_right", r.tasks_right},
          {"tasks_wrong", r.tasks_wrong},
          {"tasks_abandoned", r.tasks_abandoned},
          {"success", e.finished()},
          // No chain monitor watches real robots: these stay null, as in a
          // simulated run without one.
          {"chain_complete_s", nullptr},
          {"chain_members", nullptr},
          {"failure_cause", e.finished() ? json(nullptr) : json("target not reached")},
          {"invariants", nullptr}};
}

void write_json_file(const std::filesystem::path& path, const nlohmann::json& j) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write the results file " + path.string());
    out << j.dump(2) << "\n";
    out.close();
    if (!out) throw std::runtime_error("error while writing the results file " + path.string());
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write the results file " + path.string() + ": " + ec.message());
}

int append_batch_record(const std::filesystem::path& path, const Config& c, const nlohmann::json& results) {
  using nlohmann::json;
  std::uint64_t runs = 0;  // unsigned in JSON, as tsswarm batch writes it
  bool has_header = false;
  {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    int number = 0;
    while (in && std::getline(in, line)) {
      ++number;
      if (line.empty()) continue;
      json j;
      try {
        j = json::parse(line);
      } catch (const json::exception&) {
        throw std::runtime_error(path.string() + ":" + std::to_string(number) +
                                 ": not a JSON line; give another batch_results file");
      }
      const auto kind = j.value("kind", std::string());
      if (kind == "header") {
        if (j.value("format", std::string()) != "tsswarm-batch")
          throw std::runtime_error(path.string() + ": not a tsswarm batch results file");
        has_header = true;
      } else if (kind == "run") {
        ++runs;
      }
    }
  }
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::app);
  if (!out) throw std::runtime_error("cannot append to the results file " + path.string());
  if (!has_header) {
    json cfg = identity_json(c);
    cfg["duration_s"] = c.duration_s;
    out << json{{"kind", "header"},
                {"format", "tsswarm-batch"},
                {"format_version", 1},
                {"batch_seed", nullptr},
                {"name", c.name},
                {"source", c.source},
                {"point", nullptr},
                {"setting", nullptr},
                {"config", cfg},
                {"origin", "tsswarm-coordinator"},
                {"tsswarm_version", TSSWARM_VERSION}}
               .dump()
        << "\n";
  }
  const auto& ts = results.at("task_sequencing");
  out << json{{"kind", "run"},
              {"run", runs},
              {"seed", results.at("seed")},
              {"robots", nullptr},
              {"arena_side_m", nullptr},
              {"m", ts.at("m")},
              {"success", ts.at("success")},
              {"sequences", ts.at("sequences")},
              {"time_to_1_s", ts.at("time_to_1_s")},
              {"time_to_5_s", ts.at("time_to_5_s")},
              {"time_to_10_s", ts.at("time_to_10_s")},
              {"chain_complete_s", nullptr},
              {"chain_members", nullptr},
              {"failure_cause", ts.at("failure_cause")},
              {"simulated_time_s", results.at("experiment_time_s")},
              {"wall_time_s", results.at("wall_time_s")},
              {"variant", ts.at("variant")},
              {"state_hash", nullptr},
              {"point", nullptr},
              {"setting", nullptr}}
             .dump()
      << "\n";
  out.flush();
  if (!out) throw std::runtime_error("error while appending to the results file " + path.string());
  return static_cast<int>(runs);
}

}  // namespace tsswarm::coordinator
