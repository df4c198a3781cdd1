// Calibration files (calibration_file.hpp): a strict subset of TOML.
#include "tsswarm/runtime/i2c/calibration_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tsswarm::runtime::i2c {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  throw std::runtime_error(source + ":" + std::to_string(line) + ": " + what);
}

double parse_number(const std::string& text, const std::string& source, int line, const std::string& key) {
  const std::string t = trim(text);
  if (t.empty()) fail(source, line, "key `" + key + "`: missing value");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(t.c_str(), &end);
  if (end == t.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    fail(source, line, "key `" + key + "`: `" + t + "` is not a number");
  return v;
}

const std::vector<double>& need(const CalibrationValues& v, const std::string& source, const std::string& key,
                                std::size_t n) {
  auto it = v.find(key);
  if (it == v.end()) throw std::runtime_error(source + ": key `" + key + "`: missing");
  if (it->second.size() != n)
    throw std::runtime_error(source + ": key `" + key + "`: expected " +
                             (n == 1 ? std::string("a number") : std::to_string(n) + " numbers") + ", got " +
                             std::to_string(it->second.size()));
  return it->second;
}

void only_keys(const CalibrationValues& v, const std::string& source, std::initializer_list<const char*> keys) {
  for (const auto& [k, _] : v) {
    if (std::none_of(keys.begin(), keys.end(), [&](const char* x) { return k == x; }))
      throw std::runtime_error(source + ": key `" + k + "`: unknown key");
  }
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open calibration file: " + std::strerror(errno));
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string comment_lines(const std::string& comment) {
  std::string out;
  std::istringstream in(comment);
  std::string l;
  while (std::getline(in, l)) {
    out.append("# ");
    out.append(l);
    out.push_back('\n');
  }
  return out;
}

}  // namespace

CalibrationValues parse_calibration_text(const std::string& text, const std::string& source) {
  CalibrationValues out;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    std::string l = raw;
    const auto hash = l.find('#');
    if (hash != std::string::npos) l.resize(hash);
    l = trim(l);
    if (l.empty()) continue;
    const auto eq = l.find('=');
    if (eq == std::string::npos) fail(source, line, "expected `key = value`, got `" + l + "`");
    const std::string key = trim(l.substr(0, eq));
    if (key.empty() || key.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
      fail(source, line, "bad key `" + key + "` (lower-case letters, digits, _)");
    if (out.count(key) != 0) fail(source, line, "key `" + key + "`: defined twice");
    const std::string val = trim(l.substr(eq + 1));
    std::vector<double> nums;
    if (!val.empty() && val.front() == '[') {
      if (val.back() != ']') fail(source, line, "key `" + key + "`: unterminated array");
      std::string inner = val.substr(1, val.size() - 2);
      if (!trim(inner).empty()) {
        std::istringstream items(inner);
        std::string item;
        while (std::getline(items, item, ',')) {
          if (trim(item).empty() && items.eof()) break;  // trailing comma
          nums.push_back(parse_number(item, source, line, key));
        }
      }
    } else {
      nums.push_back(parse_number(val, source, line, key));
    }
    out[key] = std::move(nums);
  }
  return out;
}

CalibrationValues read_calibration_file(const std::string& path) { return parse_calibration_text(read_file(path), path); }

RabCalibration parse_rab_calibration(const std::string& text, const std::string& source) {
  const CalibrationValues v = parse_calibration_text(text, source);
  only_keys(v, source, {"k", "mean_raw", "distance_cm", "messages"});
  RabCalibration c;
  c.k = need(v, source, "k", 1)[0];
  if (!(c.k > 0.0)) throw std::runtime_error(source + ": key `k`: must be > 0, got " + num(c.k));
  return c;
}

GroundCalibration parse_ground_calibration(const std::string& text, const std::string& source) {
  const CalibrationValues v = parse_calibration_text(text, source);
  only_keys(v, source, {"black", "white"});
  GroundCalibration c;
  const auto& b = need(v, source, "black", 3);
  const auto& w = need(v, source, "white", 3);
  for (std::size_t i = 0; i < 3; ++i) {
    c.black[i] = b[i];
    c.white[i] = w[i];
    if (b[i] < 0 || w[i] < 0 || b[i] > 65535 || w[i] > 65535)
      throw std::runtime_error(source + ": keys `black`/`white`: cell " + std::to_string(i) +
                               " outside the raw range 0..65535");
    if (std::abs(w[i] - b[i]) < 1.0)
      throw std::runtime_error(source + ": keys `black`/`white`: cell " + std::to_string(i) +
                               " reads the same on black and white (" + num(b[i]) + ")");
  }
  return c;
}

RabCalibration read_rab_calibration(const std::string& path) { return parse_rab_calibration(read_file(path), path); }
GroundCalibration read_ground_calibration(const std::string& path) {
  return parse_ground_calibration(read_file(path), path);
}

std::array<double, 3> GroundCalibration::normalise(const std::array<std::uint16_t, 3>& raw) const {
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double span = white[i] - black[i];
    const double v = span == 0.0 ? 0.0 : (raw[i] - black[i]) / span;
    out[i] = std::clamp(v, 0.0, 1.0);
  }
  return out;
}

std::string format_rab_calibration(const RabCalibration& c, const std::string& comment) {
  std::string out = comment_lines(comment);
  out.append("k = ").append(num(c.k)).append("\n");
  return out;
}

std::string format_ground_calibration(const GroundCalibration& c, const std::string& comment) {
  auto arr = [](const std::array<double, 3>& a) {
    std::string s("[");
    for (std::size_t i = 0; i < 3; ++i) {
      if (i > 0) s.append(", ");
      s.append(num(a[i]));
    }
    s.push_back(']');
    return s;
  };
  std::string out = comment_lines(comment);
  out.append("black = ").append(arr(c.black)).append("\nwhite = ").append(arr(c.white)).append("\n");
  return out;
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
    f << text;
    f.flush();
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot replace: " + std::strerror(e));
  }
}

}  // namespace tsswarm::runtime::i2c
