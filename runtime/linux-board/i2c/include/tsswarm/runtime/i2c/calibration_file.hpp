#pragma once
// Calibration files of the I2C devices (docs/runtime/i2c.md). A strict subset
// of TOML: comments (#), blank lines, `key = number` and `key = [n, n, n]`
// lines at top level; nothing else. Every error names the file and the key
// (or line): std::runtime_error("rab.toml: key `k`: missing").
//
//   rab calibration (tsswarm-calibrate-rab):      k = 0.0867438559
//   ground calibration (tsswarm-calibrate-ground): black = [l, c, r]  white = [l, c, r]  (raw counts)
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tsswarm::runtime::i2c {

struct RabCalibration {
  double k = 0.0;  // range_cm = k * exp(a + b * raw), > 0
};

struct GroundCalibration {
  std::array<double, 3> black{0.0, 0.0, 0.0};  // raw counts on black, left/centre/right
  std::array<double, 3> white{1.0, 1.0, 1.0};  // raw counts on white (differs from black per cell)
  // 0 (black) .. 1 (white), clamped.
  std::array<double, 3> normalise(const std::array<std::uint16_t, 3>& raw) const;
};

// Parsed file: key -> numbers (one for a scalar). Throws on syntax errors.
using CalibrationValues = std::map<std::string, std::vector<double>>;
CalibrationValues parse_calibration_text(const std::string& text, const std::string& source);
CalibrationValues read_calibration_file(const std::string& path);

RabCalibration read_rab_calibration(const std::string& path);
GroundCalibration read_ground_calibration(const std::string& path);
RabCalibration parse_rab_calibration(const std::string& text, const std::string& source);
GroundCalibration parse_ground_calibration(const std::string& text, const std::string& source);

std::string format_rab_calibration(const RabCalibration& c, const std::string& comment);
std::string format_ground_calibration(const GroundCalibration& c, const std::string& comment);
// Writes atomically (temporary file + rename); throws naming the path.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace tsswarm::runtime::i2c
