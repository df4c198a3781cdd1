#include "tsswarm/app/runner.hpp"

#include <chrono>
#include <stdexcept>
#include <system_error>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/progress.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/app/snapshot.hpp"
#include "tsswarm/controller/random_walk.hpp"

namespace tsswarm::app {

namespace {

void make_parent(const std::filesystem::path& file) {
  const auto dir = file.parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create the output directory " + dir.string() +
                             (ec ? ": " + ec.message() : std::string()));
}

}  // namespace

void prepare_outputs(const Experiment& e) {
  const auto png = snapshot_path(e);
  if (png.extension() != ".png")
    throw ExperimentError("--snapshot " + png.string(), "", "the snapshot must be a .png file");
  if (std::filesystem::is_directory(results_path(e)))
    throw ExperimentError("--results " + results_path(e).string(), "", "is a directory, not a file");
  make_parent(png);
  make_parent(results_path(e));
}

RunOutcome run_experiment(const Experiment& e, std::ostream& progress_out, bool progress_tty,
                          const RunOptions& options) {
  validate_experiment(e);
  auto world = build_world(e);
  if (options.write_outputs) prepare_outputs(e);
  const controller::RandomWalkParams params = e.walk;
  world->attach_controllers([&params](const hal::RobotDevices& dev, int) {
    return std::make_unique<controller::RandomWalk>(dev, params);
  });

  const std::uint64_t steps = step_count(e);
  Progress progress(progress_out, steps, hal::kControlPeriodS, !e.output.quiet, progress_tty);
  // Wall time is measured here, in the app; the simulator never reads a clock.
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t s = 0; s < steps; ++s) {
    world->step();
    if (options.on_step) options.on_step(*world);
    progress.update(s + 1);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish(steps);

  RunOutcome out;
  out.results = results_json(e, *world, wall_s);
  if (options.write_outputs) {
    out.results_file = results_path(e);
    out.snapshot_file = snapshot_path(e);
    write_results(out.results_file, out.results);
    write_png(out.snapshot_file, render_snapshot(*world, {.size_px = 800, .margin_px = 48, .title = e.name}));
  }
  return out;
}

}  // namespace tsswarm::app
