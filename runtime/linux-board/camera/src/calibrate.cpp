// Colour-threshold calibration (calibrate.hpp).
#include "tsswarm/runtime/camera/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"
#include "tsswarm/runtime/camera/v4l2_source.hpp"

namespace tsswarm::runtime::camera {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double wrap360(double h) {
  h = std::fmod(h, 360.0);
  if (h < 0) h += 360.0;
  if (h >= 360.0) h -= 360.0;
  return h;
}
double wrap180(double d) {
  d = wrap360(d);
  return d > 180.0 ? d - 360.0 : d;
}
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const double pos = p * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const std::size_t j = std::min(i + 1, v.size() - 1);
  return v[i] + (v[j] - v[i]) * (pos - static_cast<double>(i));
}
double round_to(double x, double step) { return std::round(x / step) * step; }

const char* kUsage =
    "usage: tsswarm-calibrate-camera --colour NAME --target COL,ROW,RADIUS_PX\n"
    "                                (--frames DIR|LIST|FILE.ppm | --device /dev/videoN)\n"
    "                                [--count N] [--base CALIBRATION.toml] --out CALIBRATION.toml\n"
    "  Samples the lit pixels of a target of colour NAME (red, green, blue, orange, cyan,\n"
    "  yellow, magenta) inside the circle COL,ROW,RADIUS_PX over N frames (default 20),\n"
    "  sets that colour's HSV thresholds in the base calibration (default: built-in\n"
    "  defaults) and writes the result.\n";

}  // namespace

void sample_region(const Frame& frame, const TargetRegion& region, const CalibrateOptions& opt,
                   std::vector<Hsv>& out) {
  if (frame.format != PixelFormat::rgb24) throw std::invalid_argument("sample_region: needs an rgb24 frame");
  const int r0 = std::max(0, static_cast<int>(std::floor(region.row - region.radius_px)));
  const int r1 = std::min(frame.height - 1, static_cast<int>(std::ceil(region.row + region.radius_px)));
  const int c0 = std::max(0, static_cast<int>(std::floor(region.col - region.radius_px)));
  const int c1 = std::min(frame.width - 1, static_cast<int>(std::ceil(region.col + region.radius_px)));
  const double rr = region.radius_px * region.radius_px;
  for (int row = r0; row <= r1; ++row) {
    for (int col = c0; col <= c1; ++col) {
      const double dx = col - region.col, dy = row - region.row;
      if (dx * dx + dy * dy > rr) continue;
      const std::uint8_t* p = frame.pixel(col, row);
      const Hsv h = rgb_to_hsv(p[0], p[1], p[2]);
      if (h.val >= opt.sample_min_val && h.sat >= opt.sample_min_sat) out.push_back(h);
    }
  }
}

ColourThreshold derive_threshold(std::span<const Hsv> samples, const ColourThreshold& base, const CalibrateOptions& opt) {
  if (static_cast<int>(samples.size()) < opt.min_samples)
    throw std::runtime_error("only " + std::to_string(samples.size()) + " lit, saturated pixels in the target (need " +
                             std::to_string(opt.min_samples) + "): is the target inside the circle and lit?");
  double sx = 0, sy = 0;
  for (const Hsv& h : samples) {
    sx += std::cos(h.hue_deg / kDegPerRad);
    sy += std::sin(h.hue_deg / kDegPerRad);
  }
  const double mean = wrap360(std::atan2(sy, sx) * kDegPerRad);
  std::vector<double> dev, sat, val;
  for (const Hsv& h : samples) {
    dev.push_back(wrap180(h.hue_deg - mean));
    sat.push_back(h.sat);
    val.push_back(h.val);
  }
  const double lo = percentile(dev, 0.01) - opt.hue_margin_deg;
  const double hi = percentile(dev, 0.99) + opt.hue_margin_deg;
  if (hi - lo > 90.0)
    throw std::runtime_error("the target's hue is spread over " + std::to_string(static_cast<int>(hi - lo)) +
                             " degrees (more than 90): several colours in the circle?");
  ColourThreshold t = base;
  t.enabled = true;
  t.hue_min_deg = wrap360(round_to(mean + lo, 0.5));
  t.hue_max_deg = wrap360(round_to(mean + hi, 0.5));
  t.sat_min = std::clamp(round_to(percentile(sat, 0.02) - opt.floor_margin, 0.01), 0.1, 1.0);
  t.val_min = std::clamp(round_to(percentile(val, 0.02) - opt.floor_margin, 0.01), 0.1, 1.0);
  t.sat_max = 1.0;
  t.val_max = 1.0;
  return t;
}

int calibrate_camera_main(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  std::string colour_name, frames, device, base_path, out_path;
  TargetRegion target;
  bool have_target = false;
  int count = 20;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      out << kUsage;
      return 0;
    }
    if (i + 1 >= args.size()) {
      err << "tsswarm-calibrate-camera: " << a << " needs a value (or is unknown)\n" << kUsage;
      return 2;
    }
    const std::string& v = args[++i];
    if (a == "--colour") colour_name = v;
    else if (a == "--frames") frames = v;
    else if (a == "--device") device = v;
    else if (a == "--base") base_path = v;
    else if (a == "--out") out_path = v;
    else if (a == "--count") {
      try {
        count = std::stoi(v);
      } catch (const std::exception&) {
        count = 0;
      }
      if (count < 1) {
        err << "tsswarm-calibrate-camera: --count: expected a positive integer, got \"" << v << "\"\n";
        return 2;
      }
    } else if (a == "--target") {
      std::istringstream s(v);
      char c1 = 0, c2 = 0;
      if (!(s >> target.col >> c1 >> target.row >> c2 >> target.radius_px) || c1 != ',' || c2 != ',' ||
          target.radius_px <= 0 || !(s >> std::ws).eof()) {
        err << "tsswarm-calibrate-camera: --target: expected COL,ROW,RADIUS_PX (radius > 0), got \"" << v << "\"\n";
        return 2;
      }
      have_target = true;
    } else {
      err << "tsswarm-calibrate-camera: unknown option " << a << "\n" << kUsage;
      return 2;
    }
  }
  hal::Colour colour{};
  bool known = hal::colour_from_name(colour_name, colour);
  known = known && std::find(kDetectedColours.begin(), kDetectedColours.end(), colour) != kDetectedColours.end();
  if (!known || !have_target || out_path.empty() || frames.empty() == device.empty()) {
    err << "tsswarm-calibrate-camera: "
        << (!known ? "--colour: expected red, green, blue, orange, cyan, yellow or magenta"
                   : !have_target ? "--target is required"
                   : out_path.empty() ? "--out is required" : "give exactly one of --frames and --device")
        << "\n" << kUsage;
    return 2;
  }
  try {
    CameraCalibration cal = default_calibration();
    if (!base_path.empty()) {
      out << "step 1/5: base calibration " << base_path << "\n";
      cal = load_calibration(base_path);
    } else {
      out << "step 1/5: base calibration: built-in defaults (shared/spec/platform.md geometry)\n";
    }
    std::unique_ptr<FrameSource> src;
    if (!frames.empty()) src = std::make_unique<FileFrameSource>(frames, false);
    else src = std::make_unique<V4l2FrameSource>(device, V4l2Options{cal.width_px, cal.height_px, 4, 1000});
    out << "step 2/5: point the camera at the " << colour_name << " target; reading up to " << count
        << " frames from " << src->name() << "\n";
    std::string e;
    if (!src->open(e)) throw std::runtime_error(e);
    std::vector<Frame> got;
    for (int n = 0; n < count; ++n) {
      Frame f;
      if (!src->read(f, e)) {
        if (!frames.empty() && !got.empty() && e.find("end of frames") != std::string::npos) break;
        throw std::runtime_error(e);
      }
      if (f.width != cal.width_px || f.height != cal.height_px)
        throw std::runtime_error(src->name() + ": frame is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                                 ", the calibration expects " + std::to_string(cal.width_px) + "x" +
                                 std::to_string(cal.height_px));
      got.push_back(to_rgb(f));  // the V4L2 source gives YUYV
    }
    const CalibrateOptions opt;
    std::vector<Hsv> samples;
    for (const Frame& f : got) sample_region(f, target, opt, samples);
    out << "step 3/5: " << got.size() << " frames, " << samples.size() << " target pixels (value >= "
        << opt.sample_min_val << ", saturation >= " << opt.sample_min_sat << ") in the circle at (" << target.col
        << ", " << target.row << ") radius " << target.radius_px << " px\n";
    ColourThreshold& t = cal.threshold(colour);
    t = derive_threshold(samples, t, opt);
    out << "step 4/5: " << colour_name << ": hue " << t.hue_min_deg << ".." << t.hue_max_deg
        << (t.hue_min_deg > t.hue_max_deg ? " deg (wraps through 0)" : " deg") << ", saturation >= " << t.sat_min
        << ", value >= " << t.val_min << ", area " << t.area_min_px << ".." << t.area_max_px << " px\n";
    for (const hal::Colour other : kDetectedColours) {
      const ColourThreshold& o = cal.threshold(other);
      if (other == colour || !o.enabled) continue;
      for (double h : {o.hue_min_deg, o.hue_max_deg})
        if (hue_in_range(h, t.hue_min_deg, t.hue_max_deg))
          out << "  warning: overlaps " << hal::colour_name(other) << " (" << o.hue_min_deg << ".." << o.hue_max_deg
              << " deg); the earlier colour in red, green, blue, orange, cyan, yellow, magenta order wins\n";
    }
    validate(cal, out_path);
    BlobDetector det(cal);
    int seen = 0;
    std::vector<hal::Blob> blobs;
    for (const Frame& f : got) {
      det.detect(f, blobs);
      for (const Component& c : det.components()) {
        const double dx = c.col - target.col, dy = c.row - target.row;
        if (c.colour == colour && dx * dx + dy * dy <= target.radius_px * target.radius_px) {
          ++seen;
          break;
        }
      }
    }
    write_calibration(cal, out_path);
    out << "step 5/5: check: the " << colour_name << " target is detected in " << seen << " of " << got.size()
        << " frames; wrote " << out_path << "\n";
    if (seen == 0) err << "tsswarm-calibrate-camera: warning: the target was not detected with the new thresholds "
                          "(check the area limits and the mask)\n";
    return 0;
  } catch (const std::exception& ex) {
    err << "tsswarm-calibrate-camera: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace tsswarm::runtime::camera
