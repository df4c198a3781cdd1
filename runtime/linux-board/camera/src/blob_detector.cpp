// The blob detector (blob_detector.hpp): mask spans per row, per-pixel colour
// classes with a cheap value/saturation gate before the hue, runs of equal
// class per row, union-find over runs that overlap a run of the same class in
// the row above (4-connectivity), then area, centroid and the blob model.
#include "tsswarm/runtime/camera/blob_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tsswarm/runtime/camera/hsv.hpp"
#include "yuv_tables.hpp"

namespace tsswarm::runtime::camera {
namespace {

constexpr double kPi = std::numbers::pi;

int to255(double x) { return static_cast<int>(std::lround(x * 255.0)); }

}  // namespace

BlobDetector::BlobDetector(const CameraCalibration& cal) : cal_(cal) {
  validate(cal_, "calibration");
  gate_val_ = 255;
  gate_sat255_ = 255;
  for (const hal::Colour c : kDetectedColours) {
    const ColourThreshold& t = cal_.threshold(c);
    if (!t.enabled) continue;
    ClassRule r{c, t.hue_min_deg, t.hue_max_deg, to255(t.sat_min), to255(t.sat_max), to255(t.val_min), to255(t.val_max)};
    rules_.push_back(r);
    gate_val_ = std::min(gate_val_, r.val_min);
    gate_sat255_ = std::min(gate_sat255_, r.sat_min255);
  }
  // Mask spans: columns whose pixel centre lies in the ring.
  spans_.resize(static_cast<std::size_t>(cal_.height_px));
  const double r2 = cal_.radius_px * cal_.radius_px;
  const double ir2 = cal_.inner_radius_px * cal_.inner_radius_px;
  for (int row = 0; row < cal_.height_px; ++row) {
    Span s{0, -1, 0, -1};
    const double dy = row - cal_.centre_y_px;
    const double h2 = r2 - dy * dy;
    if (h2 >= 0) {
      const double h = std::sqrt(h2);
      s.x0 = std::max(0, static_cast<int>(std::ceil(cal_.centre_x_px - h)));
      s.x1 = std::min(cal_.width_px - 1, static_cast<int>(std::floor(cal_.centre_x_px + h)));
    }
    const double ih2 = ir2 - dy * dy;
    if (cal_.inner_radius_px > 0 && ih2 > 0) {
      // Excluded: strictly inside the inner circle.
      const double h = std::sqrt(ih2);
      s.ix0 = static_cast<int>(std::floor(cal_.centre_x_px - h)) + 1;
      s.ix1 = static_cast<int>(std::ceil(cal_.centre_x_px + h)) - 1;
    }
    spans_[static_cast<std::size_t>(row)] = s;
  }
}

inline std::uint8_t BlobDetector::classify(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
  const int mx = std::max({r, g, b});
  if (mx < gate_val_) return 0;
  const int c = mx - std::min({r, g, b});
  // saturation * 255 = c * 255 / mx, compared without dividing.
  if (c * 255 < gate_sat255_ * mx || c == 0) return 0;
  const Hsv hsv = rgb_to_hsv(r, g, b);
  for (std::size_t i = 0; i < rules_.size(); ++i) {
    const ClassRule& k = rules_[i];
    if (mx < k.val_min || mx > k.val_max) continue;
    if (c * 255 < k.sat_min255 * mx || c * 255 > k.sat_max255 * mx) continue;
    if (!hue_in_range(hsv.hue_deg, k.hue_min, k.hue_max)) continue;
    return static_cast<std::uint8_t>(i + 1);
  }
  return 0;
}

int BlobDetector::find(int i) {
  while (runs_[static_cast<std::size_t>(i)].parent != i) {
    Run& r = runs_[static_cast<std::size_t>(i)];
    r.parent = runs_[static_cast<std::size_t>(r.parent)].parent;  // path halving
    i = r.parent;
  }
  return i;
}

hal::Blob BlobDetector::to_blob(hal::Colour colour, double col, double row) const {
  const double dx = cal_.centre_x_px - col;
  const double dy = cal_.centre_y_px - row;
  double angle = kPi / 2.0 - std::atan2(dy, dx);  // [-pi/2, 3pi/2]
  if (angle > kPi) angle -= 2.0 * kPi;
  if (angle <= -kPi) angle += 2.0 * kPi;
  const double r = std::hypot(dx, dy);
  return {colour, cal_.alpha_cm * std::pow(cal_.beta, r), angle};
}

template <class Fetch>
void BlobDetector::scan_row(int row, const Fetch& fetch) {
  const Span& s = spans_[static_cast<std::size_t>(row)];
  // The row's ring part as up to two segments: [x0, x1] minus [ix0, ix1].
  int seg[2][2] = {{s.x0, s.x1}, {1, 0}};
  if (s.ix0 <= s.ix1) {
    seg[0][1] = std::min(s.x1, s.ix0 - 1);
    seg[1][0] = std::max(s.x0, s.ix1 + 1);
    seg[1][1] = s.x1;
  }
  for (const auto& sg : seg) {
    const int stop = sg[1];
    int x = sg[0];
    while (x <= stop) {
      // Fast path: most pixels are darker than every colour's val_min.
      std::uint8_t r = 0, g = 0, b = 0;
      if (!fetch(x, r, g, b)) {
        ++x;
        continue;
      }
      const std::uint8_t cls = classify(r, g, b);
      if (cls == 0) {
        ++x;
        continue;
      }
      const int start = x;
      ++x;
      while (x <= stop) {
        if (!fetch(x, r, g, b) || classify(r, g, b) != cls) break;
        ++x;
      }
      const int self = static_cast<int>(runs_.size());
      runs_.push_back({row, start, x - 1, cls, self});
    }
  }
}

void BlobDetector::detect(const Frame& frame, std::vector<hal::Blob>& out) {
  out.clear();
  kept_.clear();
  if (frame.width != cal_.width_px || frame.height != cal_.height_px ||
      frame.data.size() != static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height) *
                               static_cast<std::size_t>(frame.bytes_per_pixel()))
    throw std::invalid_argument("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", the calibration expects " + std::to_string(cal_.width_px) + "x" +
                                std::to_string(cal_.height_px));
  runs_.clear();
  std::size_t prev_begin = 0, prev_end = 0;  // runs of the previous row
  for (int row = 0; row < cal_.height_px; ++row) {
    const std::size_t row_begin = runs_.size();
    if (frame.format == PixelFormat::rgb24) {
      const std::uint8_t* p = frame.pixel(0, row);
      const int gate = gate_val_;
      scan_row(row, [p, gate](int x, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
        const std::uint8_t* q = p + 3 * x;
        r = q[0], g = q[1], b = q[2];
        return std::max(std::max(r, g), b) >= gate;
      });
    } else {
      const std::uint8_t* p = frame.data.data() + static_cast<std::size_t>(row) * static_cast<std::size_t>(frame.width) * 2u;
      // Gate without converting: max(R, G, B) = clip((y + max of the three
      // chroma terms) >> 8), and the chroma terms are shared by a pixel pair,
      // so a dark pixel costs one table load, an add and a compare.
      const detail::YuvTables& t = detail::yuv_tables();
      const int gate = gate_val_ << 8;
      int pair = -1, cmax = 0;
      scan_row(row, [p, &t, gate, &pair, &cmax](int x, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
        const std::uint8_t* q = p + 2 * (x & ~1);
        if ((x >> 1) != pair) {
          pair = x >> 1;
          cmax = std::max(std::max(t.rv[q[3]], t.gu[q[1]] + t.gv[q[3]]), t.bu[q[1]]);
        }
        const std::uint8_t y = q[(x & 1) * 2];
        if (t.y[y] + cmax < gate) return false;
        detail::yuv_pixel(t, y, q[1], q[3], r, g, b);
        return true;
      });
    }
    // Union with overlapping runs of the same class in the row above.
    std::size_t j = prev_begin;
    for (std::size_t i = row_begin; i < runs_.size(); ++i) {
      const Run cur = runs_[i];
      while (j < prev_end && runs_[j].x1 < cur.x0) ++j;
      for (std::size_t k = j; k < prev_end && runs_[k].x0 <= cur.x1; ++k) {
        if (runs_[k].cls != cur.cls) continue;
        const int a = find(static_cast<int>(i));
        const int b = find(static_cast<int>(k));
        if (a != b) runs_[static_cast<std::size_t>(std::max(a, b))].parent = std::min(a, b);
      }
    }
    prev_begin = row_begin;
    prev_end = runs_.size();
  }
  // Accumulate per root; roots are the lowest run index of each component,
  // so slots come out in raster order of each component's first pixel.
  stats_.clear();
  root_slot_.assign(runs_.size(), -1);
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const auto root = static_cast<std::size_t>(find(static_cast<int>(i)));
    if (root_slot_[root] < 0) {
      root_slot_[root] = static_cast<int>(stats_.size());
      stats_.push_back({0, 0.0, 0.0, static_cast<int>(root)});
    }
    Stats& st = stats_[static_cast<std::size_t>(root_slot_[root])];
    const Run& r = runs_[i];
    const std::int64_t len = r.x1 - r.x0 + 1;
    st.area += len;
    st.sum_col += 0.5 * static_cast<double>(r.x0 + r.x1) * static_cast<double>(len);
    st.sum_row += static_cast<double>(r.row) * static_cast<double>(len);
  }
  for (const Stats& st : stats_) {
    const ClassRule& rule = rules_[static_cast<std::size_t>(runs_[static_cast<std::size_t>(st.first)].cls - 1)];
    const ColourThreshold& t = cal_.threshold(rule.colour);
    if (st.area < t.area_min_px || st.area > t.area_max_px) continue;
    const double a = static_cast<double>(st.area);
    const Component comp{rule.colour, static_cast<int>(st.area), st.sum_col / a, st.sum_row / a};
    kept_.push_back(comp);
    const hal::Blob b = to_blob(comp.colour, comp.col, comp.row);
    if (b.distance_cm <= cal_.max_distance_cm) out.push_back(b);
  }
}

}  // namespace tsswarm::runtime::camera
