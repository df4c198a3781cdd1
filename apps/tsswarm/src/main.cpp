// tsswarm: run and check experiment files (docs/experiment-file.md), run
// batches and grids of them (docs/batches.md).
// Exit codes: 0 ok, 1 runtime failure, 2 usage or configuration error,
// 130 interrupted (Ctrl-C) batch or grid.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tsswarm/app/batch.hpp"
#include "tsswarm/app/batch_summary.hpp"
#include "tsswarm/app/config_dump.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/grid_file.hpp"
#include "tsswarm/app/movie.hpp"
#include "tsswarm/app/overrides.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/app/runner.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace {

using namespace tsswarm;

constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitInterrupted = 130;

// A usage error found after parsing (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Ctrl-C (or SIGTERM) during a batch: the first one asks the runs in flight to
// stop (their records are not written, the file stays valid and resumable);
// a second one kills the process the default way.
std::atomic<bool> g_cancel{false};
static_assert(std::atomic<bool>::is_always_lock_free);
extern "C" void on_interrupt(int sig) {
  g_cancel.store(true);
  std::signal(sig, SIG_DFL);
}
void catch_interrupts() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

// The options of one subcommand that change the experiment.
struct ConfigOptions {
  std::string file;
  std::vector<std::string> values;  // one per named override
  std::vector<int> flags;           // one per named override (flags only)
  std::vector<std::string> sets;    // --set KEY=VALUE, in order
  std::vector<CLI::Option*> opts;

  explicit ConfigOptions(CLI::App& sub) : values(app::named_overrides().size()), flags(app::named_overrides().size()) {
    sub.add_option("FILE", file, "experiment file (TOML, see docs/experiment-file.md)")->required();
    const auto named = app::named_overrides();
    for (std::size_t i = 0; i < named.size(); ++i) {
      const std::string name(named[i].option), help(named[i].help), key(named[i].key);
      if (named[i].flag) opts.push_back(sub.add_flag(name, flags[i], help + " [" + key + "]"));
      else opts.push_back(sub.add_option(name, values[i], help + " [" + key + "]")->type_name("VALUE"));
    }
    sub.add_option("--set", sets, "set any experiment-file key, e.g. --set rab.max_packets=10 (repeatable)")
        ->type_name("KEY=VALUE")
        ->allow_extra_args(false);  // one KEY=VALUE per --set, so FILE may follow
  }

  // Reads the file and applies the overrides: named options first, then
  // --set in the order given. Checks the result.
  app::Experiment experiment() const {
    app::Experiment e = app::parse_experiment_file(file);
    std::vector<app::Override> ovs;
    const auto named = app::named_overrides();
    for (std::size_t i = 0; i < named.size(); ++i)
      if (opts[i]->count() > 0) ovs.push_back(app::make_override(named[i], values[i]));
    for (const auto& s : sets) ovs.push_back(app::parse_set(s));
    app::apply_overrides(e, ovs);
    return e;
  }
};

struct OutputCli {
  std::string out, snapshot, results;
  bool quiet = false;
  explicit OutputCli(CLI::App& sub) {
    sub.add_option("--out", out, "output directory (default out/)")->type_name("DIR");
    sub.add_option("--snapshot", snapshot, "snapshot PNG (default DIR/<name>-seed<seed>.png)")->type_name("FILE");
    sub.add_option("--results", results, "results JSON (default DIR/<name>-seed<seed>.json)")->type_name("FILE");
    sub.add_flag("--quiet,-q", quiet, "no progress line and no summary");
  }
  void apply(app::Experiment& e) const {
    if (!out.empty()) e.output.dir = out;
    if (!snapshot.empty()) e.output.snapshot_png = snapshot;
    if (!results.empty()) e.output.results_json = results;
    e.output.quiet = quiet;
  }
};

struct MovieCli {
  std::string movie, frames;
  std::uint64_t every = 10;
  double fps = 10;
  int size = 720;
  explicit MovieCli(CLI::App& sub) {
    sub.add_option("--movie", movie, "write an overhead movie of the run (MJPG .avi)")->type_name("FILE");
    sub.add_option("--frames", frames, "write the movie's frames as PNGs into DIR instead (or as well)")
        ->type_name("DIR");
    sub.add_option("--movie-every", every, "one frame every N steps (default 10 = 1 per simulated second)")
        ->type_name("N");
    sub.add_option("--movie-fps", fps, "playback frame rate of the movie (default 10)")->type_name("FPS");
    sub.add_option("--movie-size", size, "frame width and height in pixels (default 720)")->type_name("PX");
  }
  bool wanted() const { return !movie.empty() || !frames.empty(); }
  app::MovieOptions options(const app::Experiment& e) const {
    app::MovieOptions o;
    o.movie = movie;
    o.frames = frames;
    o.every = every;
    o.fps = fps;
    o.size_px = size;
    o.title = e.name;
    try {
      app::check_movie_options(o);
    } catch (const std::invalid_argument& err) {
      throw UsageError(err.what());
    }
    return o;
  }
};

struct BatchCli {
  std::int64_t runs = 0, jobs = 0;
  std::string results, out;
  bool json = false, quiet = false;
  explicit BatchCli(CLI::App& sub) {
    sub.add_option("--runs", runs, "number of runs K (run i has seed derive_seed(S, i))")->required()->type_name("K");
    sub.add_option("--jobs", jobs, "runs at a time (default 0 = one per core)")->type_name("N");
    sub.add_option("--results", results, "results file, JSON lines or .csv (default DIR/<name>-batch-<S>.jsonl)")
        ->type_name("FILE");
    sub.add_option("--out", out, "output directory for the default results file (default out/)")->type_name("DIR");
    sub.add_flag("--json", json, "end the output with the summary as one JSON line");
    sub.add_flag("--quiet,-q", quiet, "no progress lines");
  }
};

struct GridCli {
  std::string file, out;
  std::optional<std::int64_t> runs, seed;
  std::int64_t jobs = 0;
  std::vector<std::string> only;
  bool json = false, quiet = false;
  explicit GridCli(CLI::App& sub) {
    sub.add_option("GRIDFILE", file, "grid file (TOML, see docs/batches.md)")->required();
    sub.add_option("--runs", runs, "runs per point (overrides the grid file)")->type_name("K");
    sub.add_option("--seed", seed, "batch seed S of every point (overrides the grid file)")->type_name("S");
    sub.add_option("--jobs", jobs, "runs at a time (default 0 = one per core)")->type_name("N");
    sub.add_option("--out", out, "output directory (default out/<grid name>/)")->type_name("DIR");
    sub.add_option("--only", only, "run only this point (repeatable)")->type_name("POINT")->allow_extra_args(false);
    sub.add_flag("--json", json, "end the output with every point's summary as one JSON line");
    sub.add_flag("--quiet,-q", quiet, "no progress lines");
  }
};

unsigned checked_jobs(std::int64_t jobs) {
  if (jobs < 0 || jobs > 4096) throw UsageError("--jobs must be 0 (one per core) to 4096, got " + std::to_string(jobs));
  return static_cast<unsigned>(jobs);
}

int do_check(const ConfigOptions& cfg) {
  const app::Experiment e = cfg.experiment();
  app::validate_experiment(e);
  const auto world = app::build_world(e);
  std::cout << "ok\n";
  std::cout << "# " << e.source << ", resolved (file + options + defaults)\n";
  std::cout << "# world: " << world->robot_count() << " robots placed, " << world->tam_count()
            << " TAMs, RAB range gain k = " << world->range_gain_k() << ", " << world->threads()
            << " thread(s), " << app::step_count(e) << " steps\n";
  std::cout << app::resolved_config_toml(e);
  return kExitOk;
}

int do_run(const ConfigOptions& cfg, const OutputCli& output, const MovieCli& movie_cli) {
  app::Experiment e = cfg.experiment();
  output.apply(e);
  std::optional<app::MovieRecorder> movie;
  app::RunOptions ro;
  if (movie_cli.wanted()) {
    const app::MovieOptions mo = movie_cli.options(e);
    app::validate_experiment(e);  // report a bad experiment before opening the movie
    movie.emplace(mo);
    ro.on_step = [&movie](const sim::World& w) { movie->on_step(w); };
  }
  const auto outcome = app::run_experiment(e, std::cerr, isatty(STDERR_FILENO) != 0, ro);
  if (movie) movie->close();
  if (!e.output.quiet) {
    app::print_summary(std::cout, outcome.results);
    std::cout << "  results  " << outcome.results_file.string() << "\n";
    std::cout << "  snapshot " << outcome.snapshot_file.string() << "\n";
    if (!movie_cli.movie.empty())
      std::cout << "  movie    " << movie_cli.movie << " (" << movie->frames() << " frames)\n";
    if (!movie_cli.frames.empty())
      std::cout << "  frames   " << movie_cli.frames << "/frame-*.png (" << movie->frames() << ")\n";
  }
  return kExitOk;
}

int do_batch(const ConfigOptions& cfg, const BatchCli& b) {
  if (b.runs < 1) throw UsageError("--runs must be at least 1, got " + std::to_string(b.runs));
  app::Experiment e = cfg.experiment();
  if (!b.out.empty()) e.output.dir = b.out;
  app::BatchOptions o;
  o.runs = static_cast<std::uint64_t>(b.runs);
  o.seed = e.world.seed;  // --seed / swarm.seed is the batch seed S
  o.jobs = checked_jobs(b.jobs);
  o.results = b.results.empty() ? app::default_batch_results(e, o.seed) : std::filesystem::path(b.results);
  o.progress = &std::cerr;  // warnings always; progress lines unless --quiet
  std::ostringstream discard;
  if (b.quiet) o.progress = &discard;
  o.progress_tty = !b.quiet && isatty(STDERR_FILENO) != 0;
  o.cancel = &g_cancel;
  catch_interrupts();
  const app::BatchOutcome out = app::run_batch(e, o);
  if (b.quiet)
    for (const auto& w : out.warnings) std::cerr << "tsswarm: warning: " << w << "\n";
  if (out.interrupted) {
    std::cerr << "tsswarm: interrupted: " << out.records.size() << " of " << o.runs << " runs are recorded in "
              << o.results.string() << "; run the same command again to do the rest\n";
    return kExitInterrupted;
  }
  const app::BatchSummary s = app::summarize(out.records);
  app::print_batch_summary(std::cout, s, e.name + " batch (seed " + std::to_string(o.seed) + ")");
  std::cout << "  results  " << o.results.string() << " (" << out.ran << " new, " << out.reused
            << " already there)\n";
  if (b.json) {
    nlohmann::json j = app::summary_json(s);
    j["name"] = e.name;
    j["batch_seed"] = o.seed;
    j["results_file"] = o.results.string();
    std::cout << j.dump() << "\n";
  }
  return kExitOk;
}

int do_grid(const GridCli& g) {
  if (g.runs && *g.runs < 1) throw UsageError("--runs must be at least 1, got " + std::to_string(*g.runs));
  if (g.seed && *g.seed < 0) throw UsageError("--seed must be a non-negative integer, got " + std::to_string(*g.seed));
  const app::GridSpec grid = app::parse_grid_file(g.file);
  app::GridOptions o;
  if (g.runs) o.runs = static_cast<std::uint64_t>(*g.runs);
  if (g.seed) o.seed = static_cast<std::uint64_t>(*g.seed);
  o.jobs = checked_jobs(g.jobs);
  o.out_dir = g.out;
  o.only = g.only;
  std::ostringstream discard;
  o.progress = g.quiet ? static_cast<std::ostream*>(&discard) : &std::cerr;
  o.progress_tty = !g.quiet && isatty(STDERR_FILENO) != 0;
  o.cancel = &g_cancel;
  // One line per point as soon as its batch is done. run_batch writes its
  // warnings to the progress stream: repeat them when that is discarded.
  o.on_point = [quiet = g.quiet](const app::GridPointResult& r, const app::BatchOutcome& out) {
    if (quiet)
      for (const auto& w : out.warnings) std::cerr << "tsswarm: warning: " << w << "\n";
    std::cout << app::grid_point_line(r) << "\n" << std::flush;
  };
  catch_interrupts();
  const auto results = app::run_grid(grid, o);
  std::cout << "\n";
  app::print_grid_table(std::cout, results);
  std::cout << "  results in " << app::grid_out_dir(grid, o).string() << "/\n";
  const bool interrupted = g_cancel.load() || (!results.empty() && results.back().interrupted);
  if (g.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& r : results) {
      nlohmann::json j = app::summary_json(r.summary);
      j["point"] = r.name;
      j["setting"] = r.setting ? nlohmann::json(*r.setting) : nlohmann::json(nullptr);
      j["robots"] = r.robots;
      j["arena_side_m"] = r.arena_side_m;
      j["duration_s"] = r.duration_s;
      j["results_file"] = r.results.string();
      j["interrupted"] = r.interrupted;
      all.push_back(std::move(j));
    }
    std::cout << nlohmann::json{{"grid", grid.name}, {"points", all}}.dump() << "\n";
  }
  if (interrupted) {
    std::cerr << "tsswarm: interrupted; run the same command again to do the rest\n";
    return kExitInterrupted;
  }
  return kExitOk;
}

int error(const std::string& msg, int code) {
  std::cerr << "tsswarm: error: " << msg << "\n";
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Kinematic simulator of an e-puck swarm (TS-Swarm).", "tsswarm"};
  cli.set_version_flag("--version", std::string("tsswarm ") + TSSWARM_VERSION);
  cli.require_subcommand(1);
  CLI::App* run = cli.add_subcommand("run", "run an experiment file; write results JSON and a snapshot PNG");
  CLI::App* check = cli.add_subcommand("check", "parse and check an experiment file, build its world, print the resolved configuration");
  CLI::App* batch = cli.add_subcommand("batch", "run an experiment K times with derived seeds; append one record per run; summary");
  CLI::App* grid = cli.add_subcommand("grid", "run a batch per point of a grid file (docs/batches.md); summary table");
  const ConfigOptions run_cfg(*run);
  const OutputCli run_out(*run);
  const MovieCli run_movie(*run);
  const ConfigOptions check_cfg(*check);
  const ConfigOptions batch_cfg(*batch);
  const BatchCli batch_opts(*batch);
  const GridCli grid_opts(*grid);

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return cli.exit(e);  // --help, --version
    return error(std::string(e.what()) + " (see tsswarm --help)", kExitUsage);
  }

  try {
    if (*check) return do_check(check_cfg);
    if (*batch) return do_batch(batch_cfg, batch_opts);
    if (*grid) return do_grid(grid_opts);
    return do_run(run_cfg, run_out, run_movie);
  } catch (const UsageError& e) {
    return error(e.what(), kExitUsage);
  } catch (const app::BatchError& e) {
    return error(e.what(), kExitUsage);
  } catch (const app::ExperimentError& e) {
    return error(e.what(), kExitUsage);
  } catch (const sim::ConfigError& e) {
    return error(e.what(), kExitUsage);
  } catch (const std::exception& e) {
    return error(e.what(), kExitFailure);
  }
}
