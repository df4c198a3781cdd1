// calibrate_proximity.cpp: see calibrate_proximity.hpp.
#include "tsswarm/lb/link/calibrate_proximity.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tsswarm::lb {
namespace {

constexpr int kSteps = 1 + hal::kProximityCount;

void keep_alive_step(EpuckLinkClient& link, int wait_ms) {
  link.command() = LinkCommand{};  // wheels 0, LEDs off during calibration
  link.sense(wait_ms);
  link.act();
  if (link.degraded()) throw std::runtime_error("proximity calibration: " + link.last_error());
}

std::array<std::uint16_t, hal::kProximityCount> measure(EpuckLinkClient& link, const ProximityCalibrationRun& run) {
  std::array<double, hal::kProximityCount> sum{};
  int got = 0, skipped = 0, missed = 0;
  while (got < run.samples) {
    keep_alive_step(link, run.wait_ms);
    const bool valid = link.fresh() && (link.sensor().flags & EPL_SEN_PROX_VALID) != 0;
    if (!valid) {
      if (++missed > run.max_missed)
        throw std::runtime_error("proximity calibration: dsPIC on " + link.device() + ": no proximity measurement in " +
                                 std::to_string(missed) + " steps (is ircom listening switched off?)");
      continue;
    }
    missed = 0;
    if (skipped < run.settle) {
      ++skipped;
      continue;
    }
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += link.sensor().prox[i];
    ++got;
  }
  std::array<std::uint16_t, hal::kProximityCount> mean{};
  for (std::size_t i = 0; i < sum.size(); ++i)
    mean[i] = static_cast<std::uint16_t>(std::lround(sum[i] / static_cast<double>(run.samples)));
  return mean;
}

void wait_operator(EpuckLinkClient& link, const ProximityCalibrationRun& run, const CalibrationOperator& op,
                   int step) {
  for (long n = 0; !op.ready(step); ++n) {
    if (run.max_wait_steps > 0 && n >= run.max_wait_steps)
      throw std::runtime_error("proximity calibration: step " + std::to_string(step) + ": no confirmation from the operator");
    keep_alive_step(link, run.wait_ms);
  }
}

std::string join(const std::array<std::uint16_t, hal::kProximityCount>& a) {
  std::ostringstream o;
  for (std::size_t i = 0; i < a.size(); ++i) o << (i ? " " : "") << a[i];
  return o.str();
}

}  // namespace

ProximityCalibration calibrate_proximity(EpuckLinkClient& link, const ProximityCalibrationRun& run,
                                         const CalibrationOperator& op) {
  if (run.samples < 1) throw std::invalid_argument("proximity calibration: samples must be >= 1");
  ProximityCalibration cal;
  cal.samples = run.samples;
  op.say("Step 1/" + std::to_string(kSteps) +
         ": remove every obstacle within 10 cm of the robot (put it alone in the middle of a table), then press Enter.");
  wait_operator(link, run, op, 1);
  cal.no_obstacle = measure(link, run);
  op.say("  no obstacle: " + join(cal.no_obstacle));
  for (int s = 0; s < hal::kProximityCount; ++s) {
    const auto k = static_cast<std::size_t>(s);
    const long deg = std::lround(hal::kProximityAngleRad[k] * 180.0 / 3.14159265358979323846);
    op.say("Step " + std::to_string(s + 2) + "/" + std::to_string(kSteps) +
           ": hold a white card in contact with proximity sensor " + std::to_string(s) + " (" + std::to_string(deg) +
           " deg, CCW from the front), then press Enter.");
    wait_operator(link, run, op, s + 2);
    const auto m = measure(link, run);
    cal.contact[k] = m[k];
    op.say("  sensor " + std::to_string(s) + " contact: " + std::to_string(m[k]));
  }
  try {
    cal.validate("proximity calibration");
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return cal;
}

}  // namespace tsswarm::lb
