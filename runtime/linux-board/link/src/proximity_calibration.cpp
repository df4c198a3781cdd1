// proximity_calibration.cpp: see proximity_calibration.hpp.
#include "tsswarm/lb/link/proximity_calibration.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tsswarm::lb {

ProximityCalibration ProximityCalibration::full_scale() {
  ProximityCalibration c;
  c.no_obstacle.fill(0);
  c.contact.fill(4095);
  return c;
}

double ProximityCalibration::normalise(int sensor, std::uint16_t reflected) const {
  const auto k = static_cast<std::size_t>(sensor);
  const double lo = no_obstacle[k];
  const double hi = contact[k];
  const double v = (static_cast<double>(reflected) - lo) / (hi - lo);
  return v < 0.0 ? 0.0 : (v > 1.0 ? 1.0 : v);
}

void ProximityCalibration::validate(const std::string& where) const {
  for (std::size_t i = 0; i < no_obstacle.size(); ++i) {
    if (static_cast<int>(contact[i]) < static_cast<int>(no_obstacle[i]) + kMinContactMargin)
      throw std::invalid_argument(where + ": sensor " + std::to_string(i) + ": contact reading " +
                                  std::to_string(contact[i]) + " is not above the no-obstacle reading " +
                                  std::to_string(no_obstacle[i]) + " by at least " +
                                  std::to_string(kMinContactMargin) + " counts");
  }
}

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

long parse_int(const std::string& s, const std::string& where) {
  const std::string t = trim(s);
  if (t.empty()) throw std::runtime_error(where + ": expected an integer");
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(t, &used, 10);
  } catch (const std::exception&) {
    throw std::runtime_error(where + ": '" + t + "' is not an integer");
  }
  if (used != t.size()) throw std::runtime_error(where + ": '" + t + "' is not an integer");
  return v;
}

std::array<std::uint16_t, hal::kProximityCount> parse_array(const std::string& value, const std::string& where) {
  const std::string v = trim(value);
  if (v.size() < 2 || v.front() != '[' || v.back() != ']')
    throw std::runtime_error(where + ": expected an array of " + std::to_string(hal::kProximityCount) +
                             " integers like [1, 2, ...]");
  std::vector<long> items;
  std::stringstream ss(v.substr(1, v.size() - 2));
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (trim(item).empty() && ss.eof()) break;  // trailing comma
    items.push_back(parse_int(item, where));
  }
  if (items.size() != static_cast<std::size_t>(hal::kProximityCount))
    throw std::runtime_error(where + ": " + std::to_string(items.size()) + " values, expected " +
                             std::to_string(hal::kProximityCount));
  std::array<std::uint16_t, hal::kProximityCount> out{};
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i] < 0 || items[i] > 4095)
      throw std::runtime_error(where + ": value " + std::to_string(items[i]) + " (sensor " + std::to_string(i) +
                               ") outside 0..4095");
    out[i] = static_cast<std::uint16_t>(items[i]);
  }
  return out;
}

}  // namespace

ProximityCalibration parse_proximity_calibration(const std::string& text, const std::string& path) {
  ProximityCalibration c;
  bool have_format = false, have_none = false, have_contact = false;
  std::stringstream in(text);
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::string here = path + ":" + std::to_string(lineno);
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) throw std::runtime_error(here + ": expected 'key = value'");
    const std::string key = trim(line.substr(0, eq));
    const std::string value = line.substr(eq + 1);
    const std::string where = here + ": " + key;
    if (key == "format") {
      if (parse_int(value, where) != 1) throw std::runtime_error(where + ": only format 1 is known");
      have_format = true;
    } else if (key == "samples") {
      c.samples = static_cast<int>(parse_int(value, where));
    } else if (key == "no_obstacle") {
      c.no_obstacle = parse_array(value, where);
      have_none = true;
    } else if (key == "contact") {
      c.contact = parse_array(value, where);
      have_contact = true;
    } else {
      throw std::runtime_error(where + ": unknown key (format, samples, no_obstacle, contact)");
    }
  }
  if (!have_format) throw std::runtime_error(path + ": format: missing (format = 1)");
  if (!have_none) throw std::runtime_error(path + ": no_obstacle: missing");
  if (!have_contact) throw std::runtime_error(path + ": contact: missing");
  try {
    c.validate(path);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
  return c;
}

ProximityCalibration load_proximity_calibration(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open proximity calibration file");
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_proximity_calibration(ss.str(), path);
}

std::string format_proximity_calibration(const ProximityCalibration& c) {
  std::ostringstream o;
  const auto arr = [&](const std::array<std::uint16_t, hal::kProximityCount>& a) {
    o << '[';
    for (std::size_t i = 0; i < a.size(); ++i) o << (i ? ", " : "") << a[i];
    o << "]\n";
  };
  o << "# e-puck proximity calibration (tsswarm-calibrate-proximity)\n"
       "# reflected IR, ADC counts, sensors 0..7 (front-right, then clockwise)\n"
       "format = 1\n"
       "samples = "
    << c.samples << "\nno_obstacle = ";
  arr(c.no_obstacle);
  o << "contact = ";
  arr(c.contact);
  return o.str();
}

void save_proximity_calibration(const ProximityCalibration& c, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write calibration file");
    f << format_proximity_calibration(c);
    if (!f.flush()) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error(path + ": cannot replace file");
}

}  // namespace tsswarm::lb
