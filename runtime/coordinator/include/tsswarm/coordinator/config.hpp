#pragma once
// The coordinator's configuration file (TOML, docs/coordinator.md).
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tsswarm::coordinator {

// A bad configuration: the message names the file and the key.
struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Config {
  std::string source;  // the file it was read from
  std::string name = "coordinator";

  // [serial]
  std::string port = "/dev/ttyUSB0";
  unsigned baud = 9600;

  // [experiment]
  std::string type = "mark1";
  std::uint64_t seed = 1;
  std::vector<std::string> tams;  // node identifiers; TAM k of the experiment is tams[k]
  int m = 0;                      // = tams.size()
  double task_duration_s = 2.0;
  int target_sequences = 10;
  double duration_s = 0;  // time cap of the experiment, s; 0 = none

  // [coordinator]
  double step_period_s = 0.01;
  double report_period_s = 10.0;    // the TAMs' periodic state report
  double discovery_period_s = 30.0; // ND is repeated this often
  double at_timeout_s = 1.0;
  int at_retries = 2;
  double transmit_timeout_s = 5.0;
  int transmit_retries = 2;
  double nd_window_s = 15.0;
  double resend_backoff_s = 2.0;    // a command that failed is tried again after this
  // While a TAM greets a robot (repeats TAM_ROBOT_HELLO), its state is asked
  // for this often (SET_LEDS with the same colour), s; 0 = never. The TAM
  // firmware does not report a byte-count change alone, so a robot that
  // sends the same ID as the last one this TAM heard would otherwise wait
  // for the next periodic report.
  double greeting_poll_s = 0.3;
  bool shutdown_tams_at_end = false;

  // [notebook]
  std::string notebook = "out/coordinator.notebook.jsonl";
  std::string results = "out/coordinator.results.json";
  std::string batch_results;  // JSON-lines results file (tsswarm batch format) a finished run is appended to; "" = none

  // A TAM is missing when silent for longer than this.
  double vanish_after_s() const { return 2.0 * report_period_s + 1.0; }
};

// Reads and checks `path`. Throws ConfigError("FILE: KEY: ...").
Config load_config(const std::filesystem::path& path);
// Parses TOML text; `source` names it in messages.
Config parse_config(const std::string& text, const std::string& source);

// What identifies an experiment run (compared when a notebook is resumed).
nlohmann::json identity_json(const Config& c);
// Everything, for the notebook header and the results.
nlohmann::json config_json(const Config& c);

}  // namespace tsswarm::coordinator
