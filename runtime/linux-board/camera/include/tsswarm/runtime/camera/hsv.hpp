#pragma once
// RGB -> HSV for one pixel, the convention of the camera calibration files:
// hue in degrees [0, 360) (0 = red, 60 = yellow, 120 = green, 180 = cyan,
// 240 = blue, 300 = magenta), saturation and value in [0, 1]. A grey pixel
// (max == min) has hue 0 and saturation 0.
#include <algorithm>
#include <cstdint>

namespace tsswarm::runtime::camera {

struct Hsv {
  double hue_deg;
  double sat;
  double val;
};

constexpr Hsv rgb_to_hsv(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const int mx = std::max({r, g, b});
  const int mn = std::min({r, g, b});
  const int c = mx - mn;
  if (mx == 0) return {0.0, 0.0, 0.0};
  const double val = mx / 255.0;
  const double sat = static_cast<double>(c) / mx;
  if (c == 0) return {0.0, 0.0, val};
  double h = 0.0;
  if (mx == r) {
    h = 60.0 * static_cast<double>(g - b) / c;
    if (h < 0.0) h += 360.0;
  } else if (mx == g) {
    h = 60.0 * static_cast<double>(b - r) / c + 120.0;
  } else {
    h = 60.0 * static_cast<double>(r - g) / c + 240.0;
  }
  if (h >= 360.0) h -= 360.0;
  return {h, sat, val};
}

// True if `hue_deg` is in [min, max], or, when min > max (the range wraps
// through 0, e.g. red 340..20), in [min, 360) or [0, max].
constexpr bool hue_in_range(double hue_deg, double min_deg, double max_deg) {
  if (min_deg <= max_deg) return hue_deg >= min_deg && hue_deg <= max_deg;
  return hue_deg >= min_deg || hue_deg <= max_deg;
}

}  // namespace tsswarm::runtime::camera
