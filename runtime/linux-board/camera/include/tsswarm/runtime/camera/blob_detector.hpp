#pragma once
// The omnidirectional blob detector: every pixel inside the mask ring is
// classified into at most one colour by its HSV thresholds (first match in
// kDetectedColours order), pixels of one colour are grouped into 4-connected
// components, components outside their colour's area limits are dropped, and
// each remaining one becomes a hal::Blob:
//   angle_rad   = pi/2 - atan2(cy - row, cx - col), wrapped to (-pi, pi]
//                 (rad, CCW, 0 = front = up in the image), sim-hal's convention;
//   distance_cm = alpha_cm * beta ^ r, r = pixel distance of the component's
//                 centroid from the mirror centre (cx, cy);
// blobs farther than max_distance_cm are dropped. Pixel (col, row) has its
// centre at the integer coordinates. Blobs come out in raster order of each
// component's first pixel. No allocation after the first frame.
#include <cstdint>
#include <vector>

#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/frame.hpp"

namespace tsswarm::runtime::camera {

// A connected component before the distance model (for the calibration tool
// and tests).
struct Component {
  hal::Colour colour;
  int area_px;
  double col, row;  // centroid, px
};

class BlobDetector {
 public:
  // Throws CalibrationError (origin "calibration") if `cal` is invalid.
  explicit BlobDetector(const CameraCalibration& cal);

  // Detects the blobs of `frame` (rgb24 or yuyv) into `out` (cleared first). Throws
  // std::invalid_argument if the frame's size is not the calibration's.
  void detect(const Frame& frame, std::vector<hal::Blob>& out);

  // The components that passed the area limits in the last detect() (all of
  // them, including those beyond max_distance_cm).
  const std::vector<Component>& components() const { return kept_; }

  // The blob a component's centroid gives (no distance cut).
  hal::Blob to_blob(hal::Colour colour, double col, double row) const;

  const CameraCalibration& calibration() const { return cal_; }

 private:
  struct Run {
    int row, x0, x1;  // inclusive columns
    std::uint8_t cls;
    int parent;
  };
  struct Stats {
    std::int64_t area = 0;
    double sum_col = 0, sum_row = 0;
    int first = 0;  // index of the root's first run (raster order)
  };
  struct ClassRule {
    hal::Colour colour;
    double hue_min, hue_max;
    int sat_min255, sat_max255;  // saturation * 255
    int val_min, val_max;        // 0..255
  };

  std::uint8_t classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const;
  // Appends the runs of one row; fetch(x, r, g, b) reads pixel x of the row
  // and returns false (r, g, b unset) if it is darker than every val_min.
  template <class Fetch>
  void scan_row(int row, const Fetch& fetch);
  int find(int i);

  CameraCalibration cal_;
  std::vector<ClassRule> rules_;
  int gate_val_ = 0;       // min over rules of val_min
  int gate_sat255_ = 0;    // min over rules of sat_min255
  // Per row: columns inside the mask, [x0, x1] minus the inner circle's
  // [ix0, ix1] (ix0 > ix1 when the row misses the inner circle).
  struct Span {
    int x0, x1, ix0, ix1;
  };
  std::vector<Span> spans_;
  std::vector<Run> runs_;
  std::vector<Stats> stats_;
  std::vector<int> root_slot_;
  std::vector<Component> kept_;
};

}  // namespace tsswarm::runtime::camera
