// Camera calibration file: TOML through toml++ (its implementation is compiled
// once for the runtime, in tsswarm_lb_toml, so that the armhf build needs no
// toml++ library; runtime/linux-board/CMakeLists.txt).
#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "tsswarm/runtime/camera/calibration.hpp"

namespace tsswarm::runtime::camera {
namespace {

struct Reader {
  const std::string& origin;

  [[noreturn]] void fail(const std::string& key, const toml::node* at, const std::string& msg) const {
    std::string m = msg;
    if (at != nullptr && at->source().begin.line > 0) m += " (line " + std::to_string(at->source().begin.line) + ")";
    throw CalibrationError(origin, key, m);
  }

  // Rejects keys of `t` not in `known`.
  template <std::size_t N>
  void only(const toml::table& t, const std::string& prefix, const std::array<const char*, N>& known) const {
    for (auto&& [k, v] : t) {
      bool ok = false;
      for (const char* n : known) ok = ok || k.str() == n;
      if (!ok) fail(prefix + std::string(k.str()), &v, "unknown key");
    }
  }

  const toml::table* table(const toml::table& t, const char* name, const std::string& key) const {
    const toml::node* n = t.get(name);
    if (n == nullptr) return nullptr;
    if (!n->is_table()) fail(key, n, "expected a table");
    return n->as_table();
  }

  // Reads a number into `out` if present (or fails if `required`).
  bool number(const toml::table& t, const char* name, const std::string& key, double& out, bool required) const {
    const toml::node* n = t.get(name);
    if (n == nullptr) {
      if (required) fail(key, &t, "missing (required)");
      return false;
    }
    if (n->is_integer()) out = static_cast<double>(n->as_integer()->get());
    else if (n->is_floating_point()) out = n->as_floating_point()->get();
    else fail(key, n, "expected a number");
    if (!std::isfinite(out)) fail(key, n, "expected a finite number");
    return true;
  }

  bool integer(const toml::table& t, const char* name, const std::string& key, int& out, bool required) const {
    const toml::node* n = t.get(name);
    if (n == nullptr) {
      if (required) fail(key, &t, "missing (required)");
      return false;
    }
    if (!n->is_integer()) fail(key, n, "expected an integer");
    const std::int64_t v = n->as_integer()->get();
    if (v < 0 || v > 100000000) fail(key, n, "expected an integer in [0, 100000000], got " + std::to_string(v));
    out = static_cast<int>(v);
    return true;
  }
};

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  std::string r = s.str();
  if (r.find_first_of(".eEn") == std::string::npos) r += ".0";
  return r;
}

void check(bool ok, const std::string& origin, const std::string& key, const std::string& msg) {
  if (!ok) throw CalibrationError(origin, key, msg);
}

}  // namespace

CameraCalibration default_calibration() {
  CameraCalibration c;
  for (const hal::Colour col : kDetectedColours) {
    ColourThreshold& t = c.threshold(col);
    t.enabled = true;
    t.sat_min = 0.5;
    t.val_min = 0.35;
    t.area_min_px = 3;
    t.area_max_px = 600;
  }
  auto hue = [&](hal::Colour col, double lo, double hi) {
    c.threshold(col).hue_min_deg = lo;
    c.threshold(col).hue_max_deg = hi;
  };
  hue(hal::Colour::red, 345, 15);  // wraps through 0
  hue(hal::Colour::orange, 20, 42);
  hue(hal::Colour::yellow, 48, 72);
  hue(hal::Colour::green, 105, 135);
  hue(hal::Colour::cyan, 165, 195);
  hue(hal::Colour::blue, 225, 255);
  hue(hal::Colour::magenta, 285, 315);
  return c;
}

void validate(const CameraCalibration& c, const std::string& origin) {
  check(c.width_px >= 2 && c.width_px <= 4096 && c.width_px % 2 == 0, origin, "image.width",
        "expected an even number of pixels in [2, 4096], got " + std::to_string(c.width_px));
  check(c.height_px >= 1 && c.height_px <= 4096, origin, "image.height",
        "expected pixels in [1, 4096], got " + std::to_string(c.height_px));
  check(c.centre_x_px >= 0 && c.centre_x_px < c.width_px, origin, "mask.centre_x_px",
        "must be inside the image (0 <= x < image.width), got " + num(c.centre_x_px));
  check(c.centre_y_px >= 0 && c.centre_y_px < c.height_px, origin, "mask.centre_y_px",
        "must be inside the image (0 <= y < image.height), got " + num(c.centre_y_px));
  check(c.radius_px > 0 && c.radius_px <= 4096, origin, "mask.radius_px", "expected (0, 4096], got " + num(c.radius_px));
  check(c.inner_radius_px >= 0 && c.inner_radius_px < c.radius_px, origin, "mask.inner_radius_px",
        "expected 0 <= inner_radius_px < radius_px, got " + num(c.inner_radius_px));
  check(c.alpha_cm > 0, origin, "distance.alpha_cm", "expected > 0, got " + num(c.alpha_cm));
  check(c.beta > 1.0 && c.beta < 2.0, origin, "distance.beta", "expected 1 < beta < 2, got " + num(c.beta));
  check(c.max_distance_cm > 0, origin, "distance.max_distance_cm", "expected > 0, got " + num(c.max_distance_cm));
  bool any = false;
  for (const hal::Colour col : kDetectedColours) {
    const ColourThreshold& t = c.threshold(col);
    if (!t.enabled) continue;
    any = true;
    const std::string k = "colours." + std::string(hal::colour_name(col)) + ".";
    check(t.hue_min_deg >= 0 && t.hue_min_deg < 360, origin, k + "hue_min_deg", "expected [0, 360), got " + num(t.hue_min_deg));
    check(t.hue_max_deg >= 0 && t.hue_max_deg < 360, origin, k + "hue_max_deg", "expected [0, 360), got " + num(t.hue_max_deg));
    check(t.sat_min >= 0 && t.sat_min <= 1, origin, k + "sat_min", "expected [0, 1], got " + num(t.sat_min));
    check(t.sat_max >= t.sat_min && t.sat_max <= 1, origin, k + "sat_max", "expected sat_min <= sat_max <= 1, got " + num(t.sat_max));
    check(t.val_min >= 0 && t.val_min <= 1, origin, k + "val_min", "expected [0, 1], got " + num(t.val_min));
    check(t.val_max >= t.val_min && t.val_max <= 1, origin, k + "val_max", "expected val_min <= val_max <= 1, got " + num(t.val_max));
    check(t.area_min_px >= 1, origin, k + "area_min_px", "expected >= 1, got " + std::to_string(t.area_min_px));
    check(t.area_max_px >= t.area_min_px, origin, k + "area_max_px",
          "expected >= area_min_px (" + std::to_string(t.area_min_px) + "), got " + std::to_string(t.area_max_px));
  }
  check(any, origin, "colours", "no colour is enabled: give at least one [colours.<name>] table");
}

CameraCalibration parse_calibration(const std::string& toml_text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    throw CalibrationError(origin, "", "TOML syntax error: " + std::string(e.description()) + " (line " +
                                           std::to_string(e.source().begin.line) + ")");
  }
  const Reader r{origin};
  r.only(root, "", std::array{"image", "mask", "distance", "colours"});
  CameraCalibration c = default_calibration();
  if (const toml::table* t = r.table(root, "image", "image")) {
    r.only(*t, "image.", std::array{"width", "height"});
    r.integer(*t, "width", "image.width", c.width_px, false);
    r.integer(*t, "height", "image.height", c.height_px, false);
  }
  if (const toml::table* t = r.table(root, "mask", "mask")) {
    r.only(*t, "mask.", std::array{"centre_x_px", "centre_y_px", "radius_px", "inner_radius_px"});
    r.number(*t, "centre_x_px", "mask.centre_x_px", c.centre_x_px, false);
    r.number(*t, "centre_y_px", "mask.centre_y_px", c.centre_y_px, false);
    r.number(*t, "radius_px", "mask.radius_px", c.radius_px, false);
    r.number(*t, "inner_radius_px", "mask.inner_radius_px", c.inner_radius_px, false);
  }
  if (const toml::table* t = r.table(root, "distance", "distance")) {
    r.only(*t, "distance.", std::array{"alpha_cm", "beta", "max_distance_cm"});
    r.number(*t, "alpha_cm", "distance.alpha_cm", c.alpha_cm, false);
    r.number(*t, "beta", "distance.beta", c.beta, false);
    r.number(*t, "max_distance_cm", "distance.max_distance_cm", c.max_distance_cm, false);
  }
  if (const toml::table* cols = r.table(root, "colours", "colours")) {
    for (auto& t : c.colours) t.enabled = false;  // the file lists what is detected
    for (auto&& [k, v] : *cols) {
      const std::string name(k.str());
      const std::string key = "colours." + name;
      hal::Colour col{};
      bool known = hal::colour_from_name(name, col);
      bool detectable = false;
      for (const hal::Colour d : kDetectedColours) detectable = detectable || (known && d == col);
      if (!detectable)
        r.fail(key, &v, "unknown colour (known: red, green, blue, orange, cyan, yellow, magenta)");
      if (!v.is_table()) r.fail(key, &v, "expected a table");
      const toml::table& t = *v.as_table();
      r.only(t, key + ".",
             std::array{"hue_min_deg", "hue_max_deg", "sat_min", "sat_max", "val_min", "val_max", "area_min_px",
                        "area_max_px"});
      ColourThreshold th;
      th.enabled = true;
      r.number(t, "hue_min_deg", key + ".hue_min_deg", th.hue_min_deg, true);
      r.number(t, "hue_max_deg", key + ".hue_max_deg", th.hue_max_deg, true);
      r.number(t, "sat_min", key + ".sat_min", th.sat_min, true);
      r.number(t, "sat_max", key + ".sat_max", th.sat_max, false);
      r.number(t, "val_min", key + ".val_min", th.val_min, true);
      r.number(t, "val_max", key + ".val_max", th.val_max, false);
      r.integer(t, "area_min_px", key + ".area_min_px", th.area_min_px, true);
      r.integer(t, "area_max_px", key + ".area_max_px", th.area_max_px, true);
      c.threshold(col) = th;
    }
  }
  validate(c, origin);
  return c;
}

CameraCalibration load_calibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CalibrationError(path, "", "cannot open the calibration file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_calibration(s.str(), path);
}

std::string to_toml(const CameraCalibration& c) {
  std::ostringstream o;
  o << "# Omnidirectional camera calibration (docs/runtime/camera.md).\n"
    << "[image]\nwidth = " << c.width_px << "\nheight = " << c.height_px << "\n\n"
    << "# Mirror circle; pixels outside radius_px or inside inner_radius_px are ignored.\n"
    << "[mask]\ncentre_x_px = " << num(c.centre_x_px) << "\ncentre_y_px = " << num(c.centre_y_px)
    << "\nradius_px = " << num(c.radius_px) << "\ninner_radius_px = " << num(c.inner_radius_px) << "\n\n"
    << "# distance_cm = alpha_cm * beta ^ pixel_radius; farther blobs are dropped.\n"
    << "[distance]\nalpha_cm = " << num(c.alpha_cm) << "\nbeta = " << num(c.beta)
    << "\nmax_distance_cm = " << num(c.max_distance_cm) << "\n";
  for (const hal::Colour col : kDetectedColours) {
    const ColourThreshold& t = c.threshold(col);
    if (!t.enabled) continue;
    o << "\n[colours." << hal::colour_name(col) << "]\n"
      << "hue_min_deg = " << num(t.hue_min_deg) << "\nhue_max_deg = " << num(t.hue_max_deg)
      << "\nsat_min = " << num(t.sat_min) << "\nsat_max = " << num(t.sat_max) << "\nval_min = " << num(t.val_min)
      << "\nval_max = " << num(t.val_max) << "\narea_min_px = " << t.area_min_px
      << "\narea_max_px = " << t.area_max_px << "\n";
  }
  return o.str();
}

void write_calibration(const CameraCalibration& c, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << to_toml(c);
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace tsswarm::runtime::camera
