#pragma once
// The calibration procedures behind tsswarm-calibrate-rab and
// tsswarm-calibrate-ground, as functions over the real drivers (the tools
// only open the bus and pass stdin/stdout; the tests pass a fake bus and
// scripted input).
#include <array>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "tsswarm/runtime/i2c/calibration_file.hpp"
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"
#include "tsswarm/runtime/i2c/rab_driver.hpp"

namespace tsswarm::runtime::i2c {

struct RabCalibrationOptions {
  double distance_cm = 20.0;  // the two robots' centres
  int messages = 100;         // received messages averaged
  int max_steps = 600;        // give up after this many steps (60 s at 100 ms)
  hal::RabPayload payload{0xCA, 0x11, 0x00, 0x00};  // what this robot sends meanwhile
};

struct RabCalibrationResult {
  double k = 0.0;
  double mean_raw = 0.0;
  int messages = 0;
};

// The driver must be started. Each step: `step()` (the tool sleeps 100 ms;
// tests advance the model), then driver.sense() and the received raw ranges
// are collected. k = distance / exp(a + b * mean raw) (platform.md range
// model; thesis A: the average signal strength over 100 messages). Prints its
// steps to `out`. Throws std::runtime_error when too few messages arrive in
// max_steps or the mean is impossible.
RabCalibrationResult calibrate_rab(RabDriver& rab, const RabCalibrationOptions& opt, std::ostream& out,
                                   const std::function<void()>& step);

struct GroundCalibrationOptions {
  int samples = 20;  // per surface, averaged
};

// Asks for black then white (a line on `in` each: Enter), averages `samples`
// raw reads per surface (`between()` runs between reads: the tool sleeps 20
// ms). Throws std::runtime_error on a bus error (naming the device) or when a
// cell reads the same on both.
GroundCalibration calibrate_ground(GroundSensorDriver& ground, const GroundCalibrationOptions& opt, std::istream& in,
                                   std::ostream& out, const std::function<void()>& between);

}  // namespace tsswarm::runtime::i2c
