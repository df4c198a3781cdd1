#pragma once
// Colour-threshold calibration from captured frames (tsswarm-calibrate-camera).
// The user points the camera at a target of one known colour (a lit LED, a
// TAM) and gives the circle in the image where it appears; the tool samples
// the lit, saturated pixels inside that circle over a number of frames and
// derives that colour's HSV thresholds:
//   hue: circular mean of the samples, range = [1st, 99th] percentile of the
//        deviations from it, widened by `hue_margin_deg` on each side (wraps
//        through 0 when it must, e.g. red);
//   sat_min / val_min: 2nd percentile minus `floor_margin` (at least 0.1);
//   sat_max = val_max = 1; area limits are kept from the base calibration.
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/frame.hpp"
#include "tsswarm/runtime/camera/hsv.hpp"

namespace tsswarm::runtime::camera {

struct TargetRegion {
  double col = 0, row = 0, radius_px = 0;  // circle in the image, px
};

struct CalibrateOptions {
  double sample_min_val = 0.25;  // pixels darker than this are not the target
  double sample_min_sat = 0.25;  // pixels greyer than this are not the target
  double hue_margin_deg = 5.0;
  double floor_margin = 0.1;
  int min_samples = 10;          // over all frames
};

// The lit, saturated pixels of `region` in `frame`, appended to `out`.
void sample_region(const Frame& frame, const TargetRegion& region, const CalibrateOptions& opt,
                   std::vector<Hsv>& out);

// Thresholds for one colour from its samples; std::runtime_error if there are
// fewer than opt.min_samples or the hue spread exceeds 90 degrees.
ColourThreshold derive_threshold(std::span<const Hsv> samples, const ColourThreshold& base, const CalibrateOptions& opt);

// The whole tool (argv without the program name); prints its steps to `out`,
// errors to `err`; returns the exit status (0 ok, 1 failure, 2 usage).
int calibrate_camera_main(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace tsswarm::runtime::camera
