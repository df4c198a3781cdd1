#pragma once
// Test helpers: a tiny renderer of omnidirectional camera frames. A blob
// (colour, distance, angle) is drawn where the calibration's model puts it:
// pixel radius r = log(distance_cm / alpha_cm) / log(beta) and, from
// angle = pi/2 - atan2(cy - row, cx - col), col = cx - r cos(pi/2 - angle),
// row = cy - r sin(pi/2 - angle). Every pixel whose centre is within
// `led_radius_px` of that point gets the LED colour (plus noise); the rest is
// a dim, slightly tinted noisy floor.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <span>
#include <string>
#include <unistd.h>

#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/hal/random_stream.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/frame.hpp"

namespace tsswarm::runtime::camera::testing {

inline constexpr double kPi = std::numbers::pi;

struct Rgb {
  int r, g, b;
};

inline std::uint8_t clamp8(double v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : std::lround(v))); }

// HSV (hue deg, s and v in [0, 1]) -> RGB 0..255.
inline Rgb hsv_to_rgb(double h, double s, double v) {
  h = std::fmod(h, 360.0);
  if (h < 0) h += 360.0;
  const double c = v * s, x = c * (1 - std::fabs(std::fmod(h / 60.0, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  if (h < 60) r = c, g = x;
  else if (h < 120) r = x, g = c;
  else if (h < 180) g = c, b = x;
  else if (h < 240) g = x, b = c;
  else if (h < 300) r = x, b = c;
  else r = c, b = x;
  return {clamp8((r + m) * 255), clamp8((g + m) * 255), clamp8((b + m) * 255)};
}

inline Rgb led_rgb(hal::Colour c) {
  const hal::Rgb8 v = hal::colour_rgb(c);
  return {v.r, v.g, v.b};
}

struct PixelPos {
  double col, row;
};

inline PixelPos blob_pixel(const CameraCalibration& cal, double distance_cm, double angle_rad) {
  const double r = std::log(distance_cm / cal.alpha_cm) / std::log(cal.beta);
  const double phi = kPi / 2.0 - angle_rad;
  return {cal.centre_x_px - r * std::cos(phi), cal.centre_y_px - r * std::sin(phi)};
}

// A floor: grey 25..70 per channel with a small independent jitter.
inline Frame floor_frame(const CameraCalibration& cal, hal::RandomStream& rng) {
  Frame f;
  f.resize(cal.width_px, cal.height_px);
  for (int row = 0; row < f.height; ++row)
    for (int col = 0; col < f.width; ++col) {
      const double base = rng.uniform(25, 70);
      std::uint8_t* p = f.pixel(col, row);
      for (int k = 0; k < 3; ++k) p[k] = clamp8(base + rng.uniform(-6, 6));
    }
  return f;
}

// Paints a disc; `noise` = +- per-channel uniform noise.
inline void paint_disc(Frame& f, double col, double row, double radius, Rgb c, hal::RandomStream* rng = nullptr,
                       double noise = 0.0) {
  const int r = static_cast<int>(std::ceil(radius)) + 1;
  for (int y = static_cast<int>(std::floor(row)) - r; y <= static_cast<int>(std::ceil(row)) + r; ++y)
    for (int x = static_cast<int>(std::floor(col)) - r; x <= static_cast<int>(std::ceil(col)) + r; ++x) {
      if (x < 0 || y < 0 || x >= f.width || y >= f.height) continue;
      if ((x - col) * (x - col) + (y - row) * (y - row) > radius * radius) continue;
      std::uint8_t* p = f.pixel(x, y);
      const double n0 = rng ? rng->uniform(-noise, noise) : 0.0;
      const double n1 = rng ? rng->uniform(-noise, noise) : 0.0;
      const double n2 = rng ? rng->uniform(-noise, noise) : 0.0;
      p[0] = clamp8(c.r + n0);
      p[1] = clamp8(c.g + n1);
      p[2] = clamp8(c.b + n2);
    }
}

// Renders `blobs` onto `f` as LED discs (LED colours at 92 % brightness,
// +-12 noise per channel).
inline void render_blobs(Frame& f, const CameraCalibration& cal, std::span<const hal::Blob> blobs,
                         hal::RandomStream& rng, double led_radius_px = 2.2) {
  for (const hal::Blob& b : blobs) {
    const PixelPos p = blob_pixel(cal, b.distance_cm, b.angle_rad);
    const Rgb c = led_rgb(b.colour);
    paint_disc(f, p.col, p.row, led_radius_px, {c.r * 92 / 100, c.g * 92 / 100, c.b * 92 / 100}, &rng, 12.0);
  }
}

// A fresh, empty directory for one test (removed by the caller's TempDir).
struct TempDir {
  explicit TempDir(const std::string& tag) {
    path = std::filesystem::temp_directory_path() /
           ("tsswarm-camera-" + tag + "-" + std::to_string(static_cast<long>(::getpid())));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

}  // namespace tsswarm::runtime::camera::testing
