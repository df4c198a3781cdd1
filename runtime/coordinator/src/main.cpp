// tsswarm-coordinator: drives real TAMs over an XBee (API mode 2) with the
// experiment code the simulator runs (docs/coordinator.md).
// Exit codes: 0 the experiment finished (target or time cap), 1 runtime
// failure (XBee, serial port, notebook), 2 usage or configuration error,
// 130 interrupted (Ctrl-C; the run can be resumed).
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>

#include "tsswarm/coordinator/coordinator.hpp"
#include "tsswarm/coordinator/serial_port.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace {

using namespace tsswarm::coordinator;

std::atomic<bool> g_stop{false};
extern "C" void on_signal(int sig) {
  g_stop.store(true);
  std::signal(sig, SIG_DFL);  // a second Ctrl-C kills at once
}

double mono_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double wall_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

const char* kDescription =
    "Drives real TAMs over an XBee in API mode 2 with the experiment code of the simulator.\n"
    "Discovers the TAMs named in CONFIG (experiment.tams, by XBee node identifier), starts the\n"
    "experiment when all have reported, steps it every coordinator.step_period_s, writes every\n"
    "event to the notebook (JSON lines) and the results in the format of `tsswarm run` (and,\n"
    "with notebook.batch_results, a `tsswarm batch` record that scripts/plot-results.py plots).\n"
    "Started again with a notebook that holds a run in progress, it replays the notebook and\n"
    "resumes the run. Exit codes: 0 finished, 1 runtime failure, 2 configuration error, 130\n"
    "interrupted (resumable). docs/coordinator.md";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kDescription, "tsswarm-coordinator"};
  std::string config_path;
  std::optional<std::string> port, notebook, results, batch_results;
  std::optional<unsigned> baud;
  std::optional<std::uint64_t> seed;
  bool quiet = false, check = false;
  app.add_option("CONFIG", config_path, "coordinator configuration (TOML), e.g. runtime/coordinator/examples/lab-mark1-3.toml")
      ->required();
  app.add_option("--port", port, "serial port of the XBee (overrides serial.port)");
  app.add_option("--baud", baud, "baud rate (overrides serial.baud; the XBee's default is 9600)");
  app.add_option("--seed", seed, "experiment seed (overrides experiment.seed)");
  app.add_option("--notebook", notebook, "notebook file (overrides notebook.path)");
  app.add_option("--results", results, "results JSON file (overrides notebook.results)");
  app.add_option("--batch-results", batch_results, "JSON-lines results file to append the run to (overrides notebook.batch_results)");
  app.add_flag("--check", check, "check the configuration, print it and exit");
  app.add_flag("-q,--quiet", quiet, "no progress lines");
  app.set_version_flag("--version", TSSWARM_VERSION);
  CLI11_PARSE(app, argc, argv);

  Config cfg;
  try {
    cfg = load_config(config_path);
    if (port) cfg.port = *port;
    if (baud) {
      if (!SerialPort::baud_supported(*baud)) throw ConfigError("--baud: unsupported baud rate " + std::to_string(*baud));
      cfg.baud = *baud;
    }
    if (seed) cfg.seed = *seed;
    if (notebook) cfg.notebook = *notebook;
    if (results) cfg.results = *results;
    if (batch_results) cfg.batch_results = *batch_results;
  } catch (const ConfigError& e) {
    std::cerr << "tsswarm-coordinator: error: " << e.what() << "\n";
    return 2;
  }
  if (check) {
    std::cout << config_json(cfg).dump(2) << "\n";
    return 0;
  }

  try {
    std::string warning;
    const auto previous = Notebook::read(cfg.notebook, &warning);
    if (!warning.empty()) std::cerr << "tsswarm-coordinator: warning: " << warning << "\n";
    Notebook::truncate_damaged_tail(cfg.notebook);
    SerialPort link(cfg.port, cfg.baud);
    Notebook nb(cfg.notebook);
    Coordinator c(cfg, link, nb, quiet ? nullptr : &std::cerr);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (!quiet)
      std::cerr << "tsswarm-coordinator: " << cfg.name << ": XBee on " << cfg.port << " at " << cfg.baud
                << " baud; notebook " << cfg.notebook << "\n";
    c.open(previous, mono_s(), wall_s());
    double next_status = mono_s() + 10.0;
    while (!c.done() && !g_stop.load()) {
      try {
        c.tick(mono_s(), wall_s());
      } catch (const DeviceError& e) {
        std::cerr << "tsswarm-coordinator: error: " << e.what() << "\n";
        c.stop(mono_s(), wall_s());
        std::cerr << "tsswarm-coordinator: the run can be resumed: run the same command again\n";
        return 1;
      }
      if (!c.xbee_error().empty()) {
        std::cerr << "tsswarm-coordinator: error: " << cfg.port << ": " << c.xbee_error() << "\n";
        c.stop(mono_s(), wall_s());
        return 1;
      }
      const double now = mono_s();
      if (!quiet && now >= next_status) {
        next_status = now + 10.0;
        int online = 0;
        std::string missing;
        for (const auto& t : c.tams().all()) {
          online += t.online ? 1 : 0;
          if (!t.online) missing += (missing.empty() ? " (missing: " : ", ") + t.ni;
        }
        if (!missing.empty()) missing += ")";
        std::cerr << "  status: " << c.status() << "; TAMs online " << online << "/" << cfg.m << missing << "; t = "
                  << c.experiment_time_s() << " s; sequences " << c.experiment().record().sequences() << "/"
                  << cfg.target_sequences << "; corrupt frames "
                  << c.link_counters().checksum_errors + c.link_counters().framing_errors << "\n";
      }
      const double wait = c.next_due_s() - mono_s();
      if (wait > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(wait, 0.05)));
    }
    if (g_stop.load()) {
      c.stop(mono_s(), wall_s());
      std::cerr << "tsswarm-coordinator: interrupted; run the same command again to resume from " << cfg.notebook
                << "\n";
      return 130;
    }
    const auto r = c.results();
    const auto& ts = r["task_sequencing"];
    const auto num = [](const nlohmann::json& v) { return v.is_number() ? v.dump() + " s" : std::string("n/a"); };
    std::cout << cfg.name << " (seed " << cfg.seed << "): " << c.status() << "; " << ts["sequences"] << " of "
              << ts["target_sequences"] << " correct sequences; 1st " << num(ts["time_to_1_s"]) << ", 5th "
              << num(ts["time_to_5_s"]) << ", 10th " << num(ts["time_to_10_s"]) << "; tasks " << ts["tasks_right"]
              << " right, " << ts["tasks_wrong"] << " wrong, " << ts["tasks_abandoned"] << " abandoned\n"
              << "  results " << cfg.results << ", notebook " << cfg.notebook << "\n";
    return 0;
  } catch (const RecoveryError& e) {
    std::cerr << "tsswarm-coordinator: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-coordinator: error: " << e.what() << "\n";
    return 1;
  }
}
