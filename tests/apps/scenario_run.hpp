#pragma once
// One headless run of an experiment file of experiments/ for the scenario
// tests: seed, RAB loss and time cap overridden, no output files; returns the
// chain monitor's report (an empty one, and a failed expectation, if the
// experiment has none).
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <sstream>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/runner.hpp"

namespace tsswarm::app::testing {

inline TaskSequencingReport run_scenario(const char* file, std::uint64_t seed, double loss, double cap_s) {
  Experiment e = parse_experiment_file(std::filesystem::path(TSSWARM_SOURCE_DIR) / "experiments" / file);
  e.world.seed = seed;
  e.world.rab.loss_probability = loss;
  e.duration_s = cap_s;
  e.output.quiet = true;
  std::ostringstream progress;
  const auto out = run_experiment(e, progress, false, {.write_outputs = false, .on_step = {}});
  EXPECT_TRUE(out.task_sequencing.has_value());
  return out.task_sequencing.value_or(TaskSequencingReport{});
}

}  // namespace tsswarm::app::testing
