#include "tsswarm/app/experiment.hpp"

#include <cmath>

#include "tsswarm/hal/step_clock.hpp"

namespace tsswarm::app {

std::uint64_t step_count(const Experiment& e) {
  // Round up to whole steps; the small tolerance keeps 600 s at 6000 steps
  // despite 0.1 not being exact in binary.
  const double steps = std::ceil(e.duration_s / hal::kControlPeriodS - 1e-9);
  return steps < 1 ? 1 : static_cast<std::uint64_t>(steps);
}

int tam_count(const Experiment& e) {
  return e.world.arena.tams < 0 ? e.world.arena.sides / 2 : e.world.arena.tams;
}

namespace {
std::filesystem::path default_output(const Experiment& e, const char* ext) {
  return e.output.dir / (e.name + "-seed" + std::to_string(e.world.seed) + ext);
}
}  // namespace

std::filesystem::path snapshot_path(const Experiment& e) {
  return e.output.snapshot_png.empty() ? default_output(e, ".png") : e.output.snapshot_png;
}

std::filesystem::path results_path(const Experiment& e) {
  return e.output.results_json.empty() ? default_output(e, ".json") : e.output.results_json;
}

ExperimentError::ExperimentError(std::string where, std::string key, const std::string& message)
    : std::runtime_error(where + ": " + (key.empty() ? std::string() : key + ": ") + message),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(message) {}

int ExperimentError::line() const {
  // WHERE is FILE:LINE:COLUMN when it has a line; options start with "--".
  if (where_.starts_with("--")) return 0;
  const auto c2 = where_.rfind(':');
  if (c2 == std::string::npos || c2 == 0) return 0;
  const auto c1 = where_.rfind(':', c2 - 1);
  if (c1 == std::string::npos) return 0;
  const std::string num = where_.substr(c1 + 1, c2 - c1 - 1);
  if (num.empty() || num.find_first_not_of("0123456789") != std::string::npos) return 0;
  return std::stoi(num);
}

}  // namespace tsswarm::app
