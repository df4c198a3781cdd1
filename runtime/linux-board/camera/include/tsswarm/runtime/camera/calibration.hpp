#pragma once
// The omnidirectional camera's calibration: image size, the mirror's mask
// circle, the pixel-radius -> distance model and the HSV thresholds and area
// limits per colour. Read from and written to a TOML file (docs/runtime/camera.md
// lists every key); defaults are the original e-puck camera's values
// (shared/spec/platform.md, camera section).
#include <array>
#include <stdexcept>
#include <string>

#include "tsswarm/hal/colour.hpp"

namespace tsswarm::runtime::camera {

// A bad calibration file: names the file, the key and what is wrong.
class CalibrationError : public std::runtime_error {
 public:
  CalibrationError(std::string file, std::string key, const std::string& message)
      : std::runtime_error(file + (key.empty() ? std::string() : ": " + key) + ": " + message),
        file_(std::move(file)),
        key_(std::move(key)) {}
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

struct ColourThreshold {
  bool enabled = false;     // a [colours.<name>] table is present
  double hue_min_deg = 0;   // [0, 360); min > max wraps through 0 (red)
  double hue_max_deg = 0;   // [0, 360)
  double sat_min = 0, sat_max = 1;  // [0, 1]
  double val_min = 0, val_max = 1;  // [0, 1]
  int area_min_px = 1;      // a component's pixel count, inclusive limits
  int area_max_px = 100000;
};

struct CameraCalibration {
  // [image]
  int width_px = 352;
  int height_px = 288;
  // [mask]: pixels outside the circle (the mirror's image) or inside the inner
  // circle (the robot's own reflection) are ignored.
  double centre_x_px = 182;  // column of the mirror centre
  double centre_y_px = 144;  // row of the mirror centre
  double radius_px = 140;
  double inner_radius_px = 0;
  // [distance]: distance_cm = alpha_cm * beta ^ (pixel radius of the blob's
  // centroid); blobs farther than max_distance_cm are dropped (the simulated
  // camera's range, 0.335 m).
  double alpha_cm = 1.25455;
  double beta = 1.03848;
  double max_distance_cm = 33.5;
  // [colours.<name>], indexed by hal::Colour.
  std::array<ColourThreshold, hal::kColourCount> colours{};

  const ColourThreshold& threshold(hal::Colour c) const { return colours[static_cast<std::size_t>(c)]; }
  ColourThreshold& threshold(hal::Colour c) { return colours[static_cast<std::size_t>(c)]; }
};

// The colours TS-Swarm needs, in the order the detector tries them.
inline constexpr std::array<hal::Colour, 7> kDetectedColours = {
    hal::Colour::red,  hal::Colour::green,  hal::Colour::blue,   hal::Colour::orange,
    hal::Colour::cyan, hal::Colour::yellow, hal::Colour::magenta};

// The original geometry with nominal thresholds for the seven colours
// (hue +-15 degrees around each LED colour's hue, saturation >= 0.5,
// value >= 0.35, 3..600 px).
CameraCalibration default_calibration();

// Reads a calibration file. Missing tables/keys keep default_calibration()'s
// geometry; a colour is detected only if its [colours.<name>] table exists,
// and such a table must give every threshold key. Unknown tables or keys,
// wrong types and out-of-range values throw CalibrationError naming `path` and
// the key (e.g. "colours.red.hue_min_deg").
CameraCalibration load_calibration(const std::string& path);
// The same from TOML text; `origin` names it in errors.
CameraCalibration parse_calibration(const std::string& toml_text, const std::string& origin);

// Checks the values (ranges, mask inside the image, ...); throws
// CalibrationError naming `origin` and the key.
void validate(const CameraCalibration& c, const std::string& origin);

// The calibration as TOML text that parse_calibration reads back unchanged.
std::string to_toml(const CameraCalibration& c);
// Writes to_toml(c) to `path` (std::runtime_error naming the path on failure).
void write_calibration(const CameraCalibration& c, const std::string& path);

}  // namespace tsswarm::runtime::camera
