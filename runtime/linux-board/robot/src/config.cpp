// The robot configuration file. toml++'s implementation is compiled once for
// the runtime (tsswarm_lb_toml, runtime/linux-board/CMakeLists.txt), so the
// static armhf robot binary needs no toml++ library for the target.
#include "tsswarm/runtime/robot/config.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string_view>
#include <variant>

#include <toml++/toml.h>

#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/wheels.hpp"

namespace tsswarm::runtime::robot {

ConfigError::ConfigError(const std::string& origin, const std::string& key, const std::string& message)
    : std::runtime_error(origin + ": " + key + ": " + message), origin_(origin), key_(key) {}

std::string bus_spec(const RobotConfig& cfg, const I2cDeviceConfig& d) { return d.bus.empty() ? cfg.i2c_bus : d.bus; }

bool opencv_camera_available() {
#if defined(TSSWARM_CAMERA_HAVE_OPENCV) && TSSWARM_CAMERA_HAVE_OPENCV
  return true;
#else
  return false;
#endif
}

namespace {

enum class Kind { boolean, integer, real, text, colour, id, bus };
enum class Check { none, wheel_speed, turn_speed, probability, non_negative, turn_steps, tasks, period_ms,
                   bus, address, tx_power, baud, timeout_ms, controller_type, transport, camera_source, path };

// Where a key's value lives. A capture-less lambda per field.
using Field = std::variant<bool& (*)(RobotConfig&), int& (*)(RobotConfig&), std::uint64_t& (*)(RobotConfig&),
                           double& (*)(RobotConfig&), std::string& (*)(RobotConfig&),
                           hal::Colour& (*)(RobotConfig&)>;

struct Key {
  std::string_view name;  // "table.key"
  Kind kind;
  Check check;
  Field field;
};

#define TSSWARM_F(type, member) \
  Field { +[](RobotConfig& c) -> type& { return c.member; } }
#define TSSWARM_MARK1(key, check) \
  Key { "mark1." #key, Kind::real, Check::check, TSSWARM_F(double, mark1.key) }

const std::array kKeys = {
    Key{"robot.id", Kind::id, Check::none, TSSWARM_F(std::string, id)},
    Key{"robot.id_file", Kind::text, Check::path, TSSWARM_F(std::string, id_file)},
    Key{"robot.seed", Kind::integer, Check::none, TSSWARM_F(std::uint64_t, seed)},
    Key{"robot.period_ms", Kind::integer, Check::period_ms, TSSWARM_F(int, period_ms)},
    Key{"robot.max_steps", Kind::integer, Check::none, TSSWARM_F(std::uint64_t, max_steps)},
    Key{"robot.log_every_steps", Kind::integer, Check::non_negative, TSSWARM_F(int, log_every_steps)},

    Key{"controller.type", Kind::text, Check::controller_type, TSSWARM_F(std::string, controller_type)},
    Key{"controller.tasks", Kind::integer, Check::tasks, TSSWARM_F(int, tasks)},
    Key{"controller.speed_cm_s", Kind::real, Check::wheel_speed, TSSWARM_F(double, walk.speed_cm_s)},
    Key{"controller.turn_speed_cm_s", Kind::real, Check::turn_speed, TSSWARM_F(double, walk.turn_speed_cm_s)},
    Key{"controller.turn_probability", Kind::real, Check::probability, TSSWARM_F(double, walk.turn_probability)},
    Key{"controller.max_turn_steps", Kind::integer, Check::turn_steps, TSSWARM_F(int, walk.max_turn_steps)},
    Key{"controller.avoid_threshold", Kind::real, Check::non_negative, TSSWARM_F(double, walk.avoid_threshold)},
    Key{"controller.led", Kind::colour, Check::none, TSSWARM_F(hal::Colour, walk.led)},
    Key{"controller.broadcast", Kind::boolean, Check::none, TSSWARM_F(bool, walk.broadcast)},

    TSSWARM_MARK1(speed_cm_s, wheel_speed),
    TSSWARM_MARK1(turn_speed_cm_s, turn_speed),
    TSSWARM_MARK1(walk_turn_probability, probability),
    Key{"mark1.walk_max_turn_steps", Kind::integer, Check::turn_steps, TSSWARM_F(int, mark1.walk_max_turn_steps)},
    TSSWARM_MARK1(avoid_threshold, non_negative),
    TSSWARM_MARK1(follow_distance_cm, non_negative),
    TSSWARM_MARK1(follow_gain, non_negative),
    TSSWARM_MARK1(link_spacing_cm, non_negative),
    TSSWARM_MARK1(link_spacing_tolerance_cm, non_negative),
    TSSWARM_MARK1(link_spacing_stop_cm, non_negative),
    TSSWARM_MARK1(link_alignment_tolerance_deg, non_negative),
    TSSWARM_MARK1(link_alignment_stop_deg, non_negative),
    TSSWARM_MARK1(link_speed_cm_s, turn_speed),
    Key{"mark1.link_close_gaps_when_established", Kind::boolean, Check::none,
        TSSWARM_F(bool, mark1.link_close_gaps_when_established)},
    Key{"mark1.link_gaps_own_neighbours_only", Kind::boolean, Check::none,
        TSSWARM_F(bool, mark1.link_gaps_own_neighbours_only)},
    TSSWARM_MARK1(link_reach_unseen_s, non_negative),
    TSSWARM_MARK1(link_keep_predecessor_s, non_negative),
    TSSWARM_MARK1(chain_tam_clearance_cm, non_negative),
    TSSWARM_MARK1(tail_spacing_tolerance_cm, non_negative),
    TSSWARM_MARK1(tail_join_timeout_s, non_negative),
    TSSWARM_MARK1(tail_sweep_speed_cm_s, turn_speed),
    TSSWARM_MARK1(tail_sweep_move_s, non_negative),
    TSSWARM_MARK1(tail_sweep_pause_s, non_negative),
    TSSWARM_MARK1(tail_probe_cm, non_negative),
    TSSWARM_MARK1(tail_probe_every_s, non_negative),
    Key{"mark1.tail_sweep_reverse", Kind::boolean, Check::none, TSSWARM_F(bool, mark1.tail_sweep_reverse)},
    Key{"mark1.tail_probe_unless_guardian", Kind::boolean, Check::none, TSSWARM_F(bool, mark1.tail_probe_unless_guardian)},
    Key{"mark1.max_branch_links", Kind::integer, Check::non_negative, TSSWARM_F(int, mark1.max_branch_links)},
    TSSWARM_MARK1(t_res_timeout_s, non_negative),
    TSSWARM_MARK1(guardian_detect_cm, non_negative),
    TSSWARM_MARK1(guardian_exit_cm, non_negative),
    TSSWARM_MARK1(task_entry_cm, non_negative),
    TSSWARM_MARK1(g_ntf_s, non_negative),
    TSSWARM_MARK1(inhibition_leave_probability, probability),
    TSSWARM_MARK1(inhibition_timeout_s, non_negative),
    TSSWARM_MARK1(inhibition_range_cm, non_negative),
    // Mark II shares the [mark1] keys and adds [mark2] (docs/controller-mark2.md).
    Key{"mark2.branch_contact_cm", Kind::real, Check::non_negative, TSSWARM_F(double, mark1.branch_contact_cm)},

    Key{"i2c.bus", Kind::bus, Check::bus, TSSWARM_F(std::string, i2c_bus)},

    Key{"rab.enabled", Kind::boolean, Check::none, TSSWARM_F(bool, rab.enabled)},
    Key{"rab.bus", Kind::bus, Check::bus, TSSWARM_F(std::string, rab.bus)},
    Key{"rab.address", Kind::integer, Check::address, TSSWARM_F(int, rab.address)},
    Key{"rab.calibration", Kind::text, Check::path, TSSWARM_F(std::string, rab.calibration)},
    Key{"rab.tx_power", Kind::integer, Check::tx_power, TSSWARM_F(int, rab_tx_power)},

    Key{"ground.enabled", Kind::boolean, Check::none, TSSWARM_F(bool, ground.enabled)},
    Key{"ground.bus", Kind::bus, Check::bus, TSSWARM_F(std::string, ground.bus)},
    Key{"ground.address", Kind::integer, Check::address, TSSWARM_F(int, ground.address)},
    Key{"ground.calibration", Kind::text, Check::path, TSSWARM_F(std::string, ground.calibration)},

    Key{"rgb_leds.enabled", Kind::boolean, Check::none, TSSWARM_F(bool, rgb_leds.enabled)},
    Key{"rgb_leds.bus", Kind::bus, Check::bus, TSSWARM_F(std::string, rgb_leds.bus)},
    Key{"rgb_leds.address", Kind::integer, Check::address, TSSWARM_F(int, rgb_leds.address)},

    Key{"link.enabled", Kind::boolean, Check::none, TSSWARM_F(bool, link.enabled)},
    Key{"link.transport", Kind::text, Check::transport, TSSWARM_F(std::string, link.transport)},
    Key{"link.device", Kind::text, Check::path, TSSWARM_F(std::string, link.device)},
    Key{"link.baud", Kind::integer, Check::baud, TSSWARM_F(int, link.baud)},
    Key{"link.timeout_ms", Kind::integer, Check::timeout_ms, TSSWARM_F(int, link.timeout_ms)},
    Key{"link.proximity_calibration", Kind::text, Check::path, TSSWARM_F(std::string, link.proximity_calibration)},

    Key{"camera.enabled", Kind::boolean, Check::none, TSSWARM_F(bool, camera.enabled)},
    Key{"camera.source", Kind::text, Check::camera_source, TSSWARM_F(std::string, camera.source)},
    Key{"camera.device", Kind::text, Check::path, TSSWARM_F(std::string, camera.device)},
    Key{"camera.calibration", Kind::text, Check::path, TSSWARM_F(std::string, camera.calibration)},
};

#undef TSSWARM_F
#undef TSSWARM_MARK1

std::string origin_of(const std::string& file, const toml::source_region& r) {
  if (r.begin.line == 0) return file;
  return file + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
}

std::string describe(const toml::node& n) {
  std::ostringstream s;
  switch (n.type()) {
    case toml::node_type::string: s << "a string (\"" << *n.value<std::string>() << "\")"; break;
    case toml::node_type::integer: s << "an integer (" << *n.value<std::int64_t>() << ")"; break;
    case toml::node_type::floating_point: s << "a floating-point number (" << *n.value<double>() << ")"; break;
    case toml::node_type::boolean: s << "a boolean"; break;
    case toml::node_type::table: s << "a table"; break;
    case toml::node_type::array: s << "an array"; break;
    default: s << "a date or time"; break;
  }
  return s.str();
}

// Range check of a number; "" = fine.
std::string check_number(Check c, double v) {
  auto in = [v](double lo, double hi) { return v >= lo && v <= hi; };
  std::ostringstream s;
  switch (c) {
    case Check::wheel_speed:
      if (!in(0, hal::kMaxWheelSpeedCmS)) s << "must be 0.." << hal::kMaxWheelSpeedCmS << " cm/s";
      break;
    case Check::turn_speed:
      if (!(v > 0 && v <= hal::kMaxWheelSpeedCmS)) s << "must be > 0 and at most " << hal::kMaxWheelSpeedCmS << " cm/s";
      break;
    case Check::probability:
      if (!in(0, 1)) s << "must be a probability, 0..1";
      break;
    case Check::non_negative:
      if (!(v >= 0)) s << "must be >= 0";
      break;
    case Check::turn_steps:
      if (!in(1, 1e6)) s << "must be 1..1000000 steps";
      break;
    case Check::tasks:
      if (!in(3, 7)) s << "must be 3..7 (Mark I sequences 3 to 7 tasks)";
      break;
    case Check::period_ms:
      if (!in(1, 10000)) s << "must be 1..10000 ms";
      break;
    case Check::bus:
      if (!in(0, 255)) s << "must be an I2C bus number, 0..255";
      break;
    case Check::address:
      if (!in(0x03, 0x77)) s << "must be a 7-bit I2C address, 0x03..0x77";
      break;
    case Check::tx_power:
      if (!in(0, 255)) s << "must be 0 (longest range) .. 255 (shortest)";
      break;
    case Check::baud:
      if (!in(1200, 4000000)) s << "must be a baud rate, 1200..4000000";
      break;
    case Check::timeout_ms:
      if (!in(1, 1000)) s << "must be 1..1000 ms";
      break;
    default: break;
  }
  return s.str();
}

std::string check_text(Check c, const std::string& v) {
  switch (c) {
    case Check::controller_type:
      if (v != "mark1" && v != "mark2" && v != "random_walk") return "must be \"mark1\", \"mark2\" or \"random_walk\"";
      break;
    case Check::transport:
      if (v != "serial" && v != "can") return "must be \"serial\" or \"can\"";
      break;
    case Check::camera_source:
      if (v == "opencv") {
        if (!opencv_camera_available()) return "camera.source = opencv needs a build with OpenCV videoio";
        break;
      }
      if (v != "v4l2" && v != "files") return "must be \"v4l2\" or \"files\" (or \"opencv\" on builds with OpenCV videoio)";
      break;
    case Check::path:
      if (v.find('\0') != std::string::npos) return "must not contain a NUL byte";
      break;
    default: break;
  }
  return "";
}

void apply(RobotConfig& cfg, const Key& k, const toml::node& n, const std::string& origin) {
  const std::string key(k.name);
  auto fail = [&](const std::string& m) { throw ConfigError(origin, key, m); };
  switch (k.kind) {
    case Kind::boolean: {
      const auto v = n.value_exact<bool>();
      if (!v) fail("must be a boolean (true/false), not " + describe(n));
      std::get<bool& (*)(RobotConfig&)>(k.field)(cfg) = *v;
      return;
    }
    case Kind::integer: {
      const auto v = n.value_exact<std::int64_t>();
      if (!v) fail("must be an integer, not " + describe(n));
      if (auto* f = std::get_if<std::uint64_t& (*)(RobotConfig&)>(&k.field)) {
        if (*v < 0) fail("must be >= 0");
        (*f)(cfg) = static_cast<std::uint64_t>(*v);
        return;
      }
      const double d = static_cast<double>(*v);
      if (auto m = check_number(k.check, d); !m.empty()) fail(m + ", not " + std::to_string(*v));
      if (*v > 2147483647) fail("is too large");
      std::get<int& (*)(RobotConfig&)>(k.field)(cfg) = static_cast<int>(*v);
      return;
    }
    case Kind::real: {
      if (!n.is_number()) fail("must be a number, not " + describe(n));
      const double v = *n.value<double>();
      if (!std::isfinite(v)) fail("must be finite");
      if (auto m = check_number(k.check, v); !m.empty()) {
        std::ostringstream s;
        s << m << ", not " << v;
        fail(s.str());
      }
      std::get<double& (*)(RobotConfig&)>(k.field)(cfg) = v;
      return;
    }
    case Kind::text: {
      const auto v = n.value_exact<std::string>();
      if (!v) fail("must be a string, not " + describe(n));
      if (auto m = check_text(k.check, *v); !m.empty()) fail(m + ", not \"" + *v + "\"");
      std::get<std::string& (*)(RobotConfig&)>(k.field)(cfg) = *v;
      return;
    }
    case Kind::colour: {
      const auto v = n.value_exact<std::string>();
      hal::Colour c{};
      if (!v) fail("must be a colour name (a string), not " + describe(n));
      if (!hal::colour_from_name(*v, c))
        fail("\"" + *v + "\" is not a colour (off, red, green, blue, orange, cyan, yellow, magenta, white)");
      std::get<hal::Colour& (*)(RobotConfig&)>(k.field)(cfg) = c;
      return;
    }
    case Kind::bus: {
      auto& out = std::get<std::string& (*)(RobotConfig&)>(k.field)(cfg);
      if (const auto i = n.value_exact<std::int64_t>()) {
        if (*i < 0 || *i > 255) fail("must be an I2C bus number 0..255 or a bus spec string, not " + std::to_string(*i));
        out = std::to_string(*i);
        return;
      }
      const auto s = n.value_exact<std::string>();
      if (!s || s->empty())
        fail("must be a bus number or a non-empty bus spec (\"/dev/i2c-3\", \"3\", \"unix:PATH\"), not " + describe(n));
      if (s->rfind("unix:", 0) == 0 && s->size() == 5) fail("\"unix:\" needs a socket path");
      out = *s;
      return;
    }
    case Kind::id: {
      auto& out = std::get<std::string& (*)(RobotConfig&)>(k.field)(cfg);
      if (const auto i = n.value_exact<std::int64_t>()) {
        if (*i < 0 || *i > 255) fail("must be 0..255 (the one-byte robot ID), not " + std::to_string(*i));
        out = std::to_string(*i);
        return;
      }
      const auto s = n.value_exact<std::string>();
      if (!s || (*s != "hostname" && *s != "file"))
        fail("must be \"hostname\", \"file\" or a number 0..255, not " + describe(n));
      out = *s;
      return;
    }
  }
}

const Key* find(std::string_view dotted) {
  for (const auto& k : kKeys)
    if (k.name == dotted) return &k;
  return nullptr;
}

bool known_table(std::string_view t) {
  for (const auto& k : kKeys) {
    const auto dot = k.name.find('.');
    if (k.name.substr(0, dot) == t) return true;
  }
  return false;
}

}  // namespace

RobotConfig parse_config(const std::string& text, const std::string& name) {
  RobotConfig cfg;
  cfg.file = name;
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(origin_of(name, e.source()), "(syntax)", std::string(e.description()));
  }
  for (const auto& [tkey, tnode] : root) {
    const std::string table(tkey.str());
    const std::string torigin = origin_of(name, tnode.source());
    if (!known_table(table))
      throw ConfigError(torigin, table,
                        "unknown table (expected robot, controller, mark1, mark2, i2c, rab, ground, rgb_leds, link, camera)");
    const auto* t = tnode.as_table();
    if (!t) throw ConfigError(torigin, table, "must be a table ([" + table + "]), not " + describe(tnode));
    for (const auto& [key, node] : *t) {
      const std::string dotted = table + "." + std::string(key.str());
      const Key* k = find(dotted);
      if (!k) throw ConfigError(origin_of(name, node.source()), dotted, "unknown key");
      apply(cfg, *k, node, origin_of(name, node.source()));
    }
  }
  if (cfg.controller_type == "mark1" || cfg.controller_type == "mark2") {
    cfg.mark1.tasks = cfg.tasks;
    cfg.mark1.variant = cfg.controller_type == "mark2" ? controller::Variant::mark2 : controller::Variant::mark1;
  }
  return cfg;
}

RobotConfig load_config(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "(file)", "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "(file)", "read error");
  return parse_config(s.str(), path);
}

std::optional<long> trailing_number(const std::string& text) {
  std::size_t i = text.size();
  while (i > 0 && text[i - 1] >= '0' && text[i - 1] <= '9') --i;
  if (i == text.size() || text.size() - i > 6) return std::nullopt;
  return std::stol(text.substr(i));
}

std::uint8_t resolve_robot_id(const RobotConfig& cfg, const std::string& hostname) {
  std::optional<long> id;
  std::string source;
  if (cfg.id == "hostname") {
    id = trailing_number(hostname);
    source = "the host name \"" + hostname + "\"";
  } else if (cfg.id == "file") {
    std::ifstream in(cfg.id_file);
    if (!in) throw ConfigError(cfg.file, "robot.id_file", "\"" + cfg.id_file + "\" cannot be read");
    std::string line;
    std::getline(in, line);
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r' || line.back() == '\t')) line.pop_back();
    std::size_t b = line.find_first_not_of(" \t");
    line = b == std::string::npos ? "" : line.substr(b);
    if (!line.empty() && line.find_first_not_of("0123456789") == std::string::npos && line.size() <= 6)
      id = std::stol(line);
    source = "the file \"" + cfg.id_file + "\" (\"" + line + "\")";
  } else {
    id = std::stol(cfg.id);  // checked 0..255 by the parser
    source = "robot.id";
  }
  if (!id) throw ConfigError(cfg.file, "robot.id", "no robot number in " + source);
  if (*id < 0 || *id > 255) throw ConfigError(cfg.file, "robot.id", "the number in " + source + " is not 0..255");
  return static_cast<std::uint8_t>(*id);
}

}  // namespace tsswarm::runtime::robot
