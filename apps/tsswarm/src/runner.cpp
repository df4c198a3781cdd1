#include "tsswarm/app/runner.hpp"

#include <chrono>
#include <span>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/progress.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/app/chain_monitor.hpp"
#include "tsswarm/app/snapshot.hpp"
#include "tsswarm/app/tam_experiment_run.hpp"
#include "tsswarm/controller/mark1_controller.hpp"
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

// Gives every robot its controller (controller.type). Returns the Mark I
// controllers in robot order (empty for another controller type), which the
// world owns and keeps for the whole run.
std::vector<const controller::Mark1Controller*> attach_controllers(sim::World& w, const Experiment& e) {
  std::vector<const controller::Mark1Controller*> mark1;
  if (e.controller_type == "mark1" || e.controller_type == "mark2") {
    controller::Mark1Params params = e.mark1;
    params.tasks = tam_count(e);
    params.variant = e.controller_type == "mark2" ? controller::Variant::mark2 : controller::Variant::mark1;
    mark1.resize(static_cast<std::size_t>(w.robot_count()), nullptr);
    w.attach_controllers([&params, &mark1](const hal::RobotDevices& dev, int i) {
      auto c = std::make_unique<controller::Mark1Controller>(dev, params);
      mark1[static_cast<std::size_t>(i)] = c.get();
      return c;
    });
  } else if (e.controller_type == "random_walk") {
    const controller::RandomWalkParams params = e.walk;
    w.attach_controllers([&params](const hal::RobotDevices& dev, int) {
      return std::make_unique<controller::RandomWalk>(dev, params);
    });
  } else {
    throw std::logic_error("unknown controller type \"" + e.controller_type + "\"");
  }
  return mark1;
}

// The chain monitor watches the Mark I robots (`mark1`, in robot order) and
// fills chain_complete_s, chain_members and failure_cause of the report;
// none for another controller or without a TAM experiment.
std::unique_ptr<ChainMonitor> make_run_monitor(const Experiment& e,
                                               std::span<const controller::Mark1Controller* const> mark1,
                                               const TamExperimentRun* tams) {
  if (mark1.empty() || !tams) return nullptr;
  return std::make_unique<ChainMonitor>(tam_count(e), mark1, tams->record().hidden_colours);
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
  const auto mark1_robots = attach_controllers(*world, e);
  // The TAM experiment sets the TAMs' colours before the first step.
  const auto tams = TamExperimentRun::create(*world, e);
  const auto monitor = make_run_monitor(e, mark1_robots, tams.get());

  // duration_s is the time cap; a TAM experiment may finish earlier.
  const std::uint64_t steps = step_count(e);
  Progress progress(progress_out, steps, hal::kControlPeriodS, !e.output.quiet, progress_tty);
  // Wall time is measured here, in the app; the simulator never reads a clock.
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint64_t s = 0; s < steps; ++s) {
    world->step();
    if (tams) tams->step();
    if (monitor) monitor->after_step(*world);
    if (options.on_step) options.on_step(*world);
    progress.update(s + 1);
    if (tams && tams->finished()) break;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  progress.finish(world->steps_done());

  RunOutcome out;
  if (tams) {
    out.task_sequencing = tams->report();
    if (monitor) monitor->fill(*world, *out.task_sequencing);
  }
  out.results = results_json(e, *world, wall_s, out.task_sequencing);
  if (options.write_outputs) {
    out.results_file = results_path(e);
    out.snapshot_file = snapshot_path(e);
    write_results(out.results_file, out.results);
    write_png(out.snapshot_file, render_snapshot(*world, {.size_px = 800, .margin_px = 48, .title = e.name}));
  }
  return out;
}

}  // namespace tsswarm::app
