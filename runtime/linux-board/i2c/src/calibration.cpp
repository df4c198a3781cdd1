// Calibration procedures (calibration.hpp).
#include "tsswarm/runtime/i2c/calibration.hpp"

#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace tsswarm::runtime::i2c {

RabCalibrationResult calibrate_rab(RabDriver& rab, const RabCalibrationOptions& opt, std::ostream& out,
                                   const std::function<void()>& step) {
  if (opt.messages <= 0 || !(opt.distance_cm > 0.0)) throw std::invalid_argument("calibrate_rab: bad options");
  out << "Range-and-bearing calibration (k of range_cm = k * exp(a + b * raw)).\n"
      << "1. Place two robots with their centres " << opt.distance_cm << " cm apart, nothing in between.\n"
      << "2. Run this tool on both robots at the same time (each sends and receives).\n"
      << "3. Averaging " << opt.messages << " received messages...\n";
  rab.send_all(opt.payload);
  rab.act();
  double sum = 0.0;
  int n = 0;
  for (int s = 0; s < opt.max_steps && n < opt.messages; ++s) {
    step();
    rab.sense();
    for (std::uint16_t raw : rab.raw_ranges()) {
      if (n >= opt.messages) break;
      sum += raw;
      ++n;
    }
    if (rab.degraded() && s % 10 == 0) out << "   (bus problem: " << rab.last_error() << ")\n";
    if (s % 10 == 9) out << "   " << n << " / " << opt.messages << " messages\n";
  }
  rab.silence();
  rab.act();
  if (n < opt.messages)
    throw std::runtime_error("RAB calibration: only " + std::to_string(n) + " of " + std::to_string(opt.messages) +
                             " messages received in " + std::to_string(opt.max_steps) +
                             " steps; is the other robot running this tool?" +
                             (rab.last_error().empty() ? std::string() : " Last error: " + rab.last_error()));
  RabCalibrationResult r;
  r.messages = n;
  r.mean_raw = sum / n;
  r.k = opt.distance_cm / std::exp(kRabRangeA + kRabRangeB * r.mean_raw);
  if (!(r.k > 0.0) || !std::isfinite(r.k)) throw std::runtime_error("RAB calibration: impossible k");
  out << "4. Mean raw range " << r.mean_raw << " over " << n << " messages: k = " << r.k << "\n";
  return r;
}

GroundCalibration calibrate_ground(GroundSensorDriver& ground, const GroundCalibrationOptions& opt, std::istream& in,
                                   std::ostream& out, const std::function<void()>& between) {
  if (opt.samples <= 0) throw std::invalid_argument("calibrate_ground: bad options");
  GroundCalibration cal;
  out << "Ground sensor calibration (three cells: left, centre, right).\n";
  const char* names[2] = {"BLACK", "WHITE"};
  for (int surface = 0; surface < 2; ++surface) {
    out << (surface + 1) << ". Put the robot with all three cells on a " << names[surface]
        << " surface, then press Enter.\n";
    out.flush();
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error("ground calibration: input closed, aborted");
    std::array<double, 3> sum{};
    for (int i = 0; i < opt.samples; ++i) {
      std::array<std::uint16_t, 3> raw{};
      if (I2cResult r = ground.read_raw(raw); !r)
        throw std::runtime_error("ground calibration: ground sensor: " + r.message());
      for (std::size_t c = 0; c < 3; ++c) sum[c] += raw[c];
      between();
    }
    auto& dst = surface == 0 ? cal.black : cal.white;
    for (std::size_t c = 0; c < 3; ++c) dst[c] = sum[c] / opt.samples;
    out << "   " << names[surface] << ": " << dst[0] << ", " << dst[1] << ", " << dst[2] << "\n";
  }
  for (std::size_t c = 0; c < 3; ++c) {
    if (std::abs(cal.white[c] - cal.black[c]) < 1.0)
      throw std::runtime_error("ground calibration: cell " + std::to_string(c) +
                               " reads the same on black and white; check the surfaces and the sensor");
  }
  return cal;
}

}  // namespace tsswarm::runtime::i2c
