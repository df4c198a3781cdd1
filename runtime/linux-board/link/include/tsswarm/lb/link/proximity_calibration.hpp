#pragma once
// Proximity calibration: per sensor, the reflected-IR reading (ADC counts,
// as in the SENSOR frame) with no obstacle in range and with a white
// obstacle in contact. The hal value is the linear map of the reading onto
// [0, 1] between the two (0 = nothing in range, 1 = contact), clamped.
//
// File (a small TOML subset; written by tsswarm-calibrate-proximity):
//   # comment
//   format = 1
//   samples = 20                                  (optional, informative)
//   no_obstacle = [12, 10, 9, 8, 8, 9, 11, 12]    8 integers 0..4095
//   contact = [3500, 3400, ...]                   8 integers, each > no_obstacle + 50
// Errors name the file, the line and the key.
#include <array>
#include <cstdint>
#include <string>

#include "tsswarm/hal/proximity_sensors.hpp"

namespace tsswarm::lb {

inline constexpr int kMinContactMargin = 50;  // ADC counts between the two levels

struct ProximityCalibration {
  std::array<std::uint16_t, hal::kProximityCount> no_obstacle{};
  std::array<std::uint16_t, hal::kProximityCount> contact{};
  int samples = 0;

  // 0 .. 4095 with nothing subtracted: a usable default before calibrating.
  static ProximityCalibration full_scale();
  // reading (ADC counts) -> hal value in [0, 1].
  double normalise(int sensor, std::uint16_t reflected) const;
  // Throws std::invalid_argument naming the sensor if contact is not above
  // no_obstacle by kMinContactMargin.
  void validate(const std::string& where) const;
};

// Throws std::runtime_error "<path>:<line>: <key>: ..." on any problem.
ProximityCalibration load_proximity_calibration(const std::string& path);
// Parses the text of a file (path is only used in messages).
ProximityCalibration parse_proximity_calibration(const std::string& text, const std::string& path);
std::string format_proximity_calibration(const ProximityCalibration& c);
void save_proximity_calibration(const ProximityCalibration& c, const std::string& path);

}  // namespace tsswarm::lb
