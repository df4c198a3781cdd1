#include "tsswarm/app/config_keys.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "tsswarm/hal/wheels.hpp"

namespace tsswarm::app {

namespace {

// A capture-less accessor for one field of an Experiment.
#define TSSWARM_FIELD(type, member) \
  KeyField { +[](Experiment& e) -> type& { return e.member; } }

const std::array kKeys = {
    KeySpec{"name", KeyKind::text, KeyCheck::name, TSSWARM_FIELD(std::string, name)},
    KeySpec{"duration_s", KeyKind::real, KeyCheck::duration, TSSWARM_FIELD(double, duration_s)},
    KeySpec{"tam_colours", KeyKind::colour_list, KeyCheck::none,
            TSSWARM_FIELD(std::vector<hal::Colour>, world.tam_colours)},

    KeySpec{"arena.sides", KeyKind::integer, KeyCheck::none, TSSWARM_FIELD(int, world.arena.sides)},
    KeySpec{"arena.side_m", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.arena.side_m)},
    KeySpec{"arena.tams", KeyKind::integer, KeyCheck::none, TSSWARM_FIELD(int, world.arena.tams)},

    KeySpec{"tam.size_m", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.tam.size_m)},
    KeySpec{"tam.wall_thickness_m", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.tam.wall_thickness_m)},

    KeySpec{"swarm.robots", KeyKind::integer, KeyCheck::none, TSSWARM_FIELD(int, world.robots)},
    KeySpec{"swarm.seed", KeyKind::seed, KeyCheck::none, TSSWARM_FIELD(std::uint64_t, world.seed)},
    KeySpec{"swarm.threads", KeyKind::integer, KeyCheck::none, TSSWARM_FIELD(int, world.threads)},

    KeySpec{"rab.range_m", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.rab.range_m)},
    KeySpec{"rab.max_packets", KeyKind::integer, KeyCheck::none, TSSWARM_FIELD(int, world.rab.max_packets)},
    KeySpec{"rab.loss_probability", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.rab.loss_probability)},
    KeySpec{"rab.range_noise_stddev_cm", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.rab.range_noise_stddev_cm)},
    KeySpec{"rab.bearing_noise_stddev_rad", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.rab.bearing_noise_stddev_rad)},
    KeySpec{"rab.realistic_range_noise", KeyKind::boolean, KeyCheck::none,
            TSSWARM_FIELD(bool, world.rab.realistic_range_noise)},
    KeySpec{"rab.range_gain_k", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.rab.range_gain_k)},
    KeySpec{"rab.occlusion", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, world.rab.occlusion)},

    KeySpec{"camera.range_m", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.camera.range_m)},
    KeySpec{"camera.occlusion", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, world.camera.occlusion)},
    KeySpec{"camera.distance_noise_stddev_cm", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.camera.distance_noise_stddev_cm)},
    KeySpec{"camera.angle_noise_stddev_rad", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.camera.angle_noise_stddev_rad)},
    KeySpec{"camera.miss_probability", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.camera.miss_probability)},

    KeySpec{"proximity.range_m", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.proximity.range_m)},
    KeySpec{"proximity.noise_stddev", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.proximity.noise_stddev)},

    KeySpec{"ground.floor_reflectance", KeyKind::real, KeyCheck::none,
            TSSWARM_FIELD(double, world.ground.floor_reflectance)},
    KeySpec{"ground.noise_stddev", KeyKind::real, KeyCheck::none, TSSWARM_FIELD(double, world.ground.noise_stddev)},

    KeySpec{"controller.type", KeyKind::text, KeyCheck::controller_type, TSSWARM_FIELD(std::string, controller_type)},
    KeySpec{"controller.speed_cm_s", KeyKind::real, KeyCheck::wheel_speed, TSSWARM_FIELD(double, walk.speed_cm_s)},
    KeySpec{"controller.turn_speed_cm_s", KeyKind::real, KeyCheck::turn_speed,
            TSSWARM_FIELD(double, walk.turn_speed_cm_s)},
    KeySpec{"controller.turn_probability", KeyKind::real, KeyCheck::probability,
            TSSWARM_FIELD(double, walk.turn_probability)},
    KeySpec{"controller.max_turn_steps", KeyKind::integer, KeyCheck::turn_steps,
            TSSWARM_FIELD(int, walk.max_turn_steps)},
    KeySpec{"controller.avoid_threshold", KeyKind::real, KeyCheck::non_negative,
            TSSWARM_FIELD(double, walk.avoid_threshold)},
    KeySpec{"controller.led", KeyKind::colour, KeyCheck::none, TSSWARM_FIELD(hal::Colour, walk.led)},
    KeySpec{"controller.broadcast", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, walk.broadcast)},

    // [mark1]: the Mark I controller's tuning keys (controller::Mark1Params,
    // docs/controller-mark1.md). Not Mark1Params::tasks: the runner sets it
    // to the number of TAMs. The controller checks the values again.
    KeySpec{"mark1.speed_cm_s", KeyKind::real, KeyCheck::wheel_speed, TSSWARM_FIELD(double, mark1.speed_cm_s)},
    KeySpec{"mark1.turn_speed_cm_s", KeyKind::real, KeyCheck::turn_speed, TSSWARM_FIELD(double, mark1.turn_speed_cm_s)},
    KeySpec{"mark1.walk_turn_probability", KeyKind::real, KeyCheck::probability, TSSWARM_FIELD(double, mark1.walk_turn_probability)},
    KeySpec{"mark1.walk_max_turn_steps", KeyKind::integer, KeyCheck::turn_steps, TSSWARM_FIELD(int, mark1.walk_max_turn_steps)},
    KeySpec{"mark1.avoid_threshold", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.avoid_threshold)},
    KeySpec{"mark1.follow_distance_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.follow_distance_cm)},
    KeySpec{"mark1.follow_gain", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.follow_gain)},
    KeySpec{"mark1.link_spacing_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_spacing_cm)},
    KeySpec{"mark1.link_spacing_tolerance_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_spacing_tolerance_cm)},
    KeySpec{"mark1.link_spacing_stop_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_spacing_stop_cm)},
    KeySpec{"mark1.link_alignment_tolerance_deg", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_alignment_tolerance_deg)},
    KeySpec{"mark1.link_alignment_stop_deg", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_alignment_stop_deg)},
    KeySpec{"mark1.link_speed_cm_s", KeyKind::real, KeyCheck::turn_speed, TSSWARM_FIELD(double, mark1.link_speed_cm_s)},
    KeySpec{"mark1.link_close_gaps_when_established", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, mark1.link_close_gaps_when_established)},
    KeySpec{"mark1.link_gaps_own_neighbours_only", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, mark1.link_gaps_own_neighbours_only)},
    KeySpec{"mark1.link_reach_unseen_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_reach_unseen_s)},
    KeySpec{"mark1.link_keep_predecessor_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.link_keep_predecessor_s)},
    KeySpec{"mark1.chain_tam_clearance_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.chain_tam_clearance_cm)},
    KeySpec{"mark1.tail_spacing_tolerance_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_spacing_tolerance_cm)},
    KeySpec{"mark1.tail_join_timeout_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_join_timeout_s)},
    KeySpec{"mark1.tail_sweep_speed_cm_s", KeyKind::real, KeyCheck::turn_speed, TSSWARM_FIELD(double, mark1.tail_sweep_speed_cm_s)},
    KeySpec{"mark1.tail_sweep_move_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_sweep_move_s)},
    KeySpec{"mark1.tail_sweep_pause_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_sweep_pause_s)},
    KeySpec{"mark1.tail_probe_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_probe_cm)},
    KeySpec{"mark1.tail_probe_every_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.tail_probe_every_s)},
    KeySpec{"mark1.tail_probe_unless_guardian", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, mark1.tail_probe_unless_guardian)},
    KeySpec{"mark1.max_branch_links", KeyKind::integer, KeyCheck::non_negative, TSSWARM_FIELD(int, mark1.max_branch_links)},
    KeySpec{"mark1.tail_sweep_reverse", KeyKind::boolean, KeyCheck::none, TSSWARM_FIELD(bool, mark1.tail_sweep_reverse)},
    KeySpec{"mark1.t_res_timeout_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.t_res_timeout_s)},
    KeySpec{"mark1.guardian_detect_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.guardian_detect_cm)},
    KeySpec{"mark1.guardian_exit_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.guardian_exit_cm)},
    KeySpec{"mark1.task_entry_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.task_entry_cm)},
    KeySpec{"mark1.g_ntf_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.g_ntf_s)},
    KeySpec{"mark1.inhibition_leave_probability", KeyKind::real, KeyCheck::probability, TSSWARM_FIELD(double, mark1.inhibition_leave_probability)},
    KeySpec{"mark1.inhibition_timeout_s", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.inhibition_timeout_s)},
    KeySpec{"mark1.inhibition_range_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.inhibition_range_cm)},

    // [mark2]: what only Mark II has; Mark II shares every [mark1] key.
    KeySpec{"mark2.branch_contact_cm", KeyKind::real, KeyCheck::non_negative, TSSWARM_FIELD(double, mark1.branch_contact_cm)},

    KeySpec{"experiment.variant", KeyKind::text, KeyCheck::experiment_variant,
            TSSWARM_FIELD(std::string, experiment_variant)},
    KeySpec{"experiment.task_duration_s", KeyKind::real, KeyCheck::duration,
            TSSWARM_FIELD(double, sequencing.task_duration_s)},
    KeySpec{"experiment.target_sequences", KeyKind::integer, KeyCheck::target_sequences,
            TSSWARM_FIELD(int, sequencing.target_sequences)},
};

#undef TSSWARM_FIELD

constexpr std::array<std::string_view, 11> kTables = {"arena",  "tam",        "swarm",      "rab",   "camera", "proximity",
                                                      "ground", "controller", "experiment", "mark1", "mark2"};
constexpr std::array<std::string_view, 4> kPatchKeys = {"x_m", "y_m", "radius_m", "reflectance"};

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The app-level check of a numeric value; "" = fine.
std::string check_number(KeyCheck c, double v) {
  switch (c) {
    case KeyCheck::duration:
      if (!(v > 0)) return "must be greater than 0 s (got " + format_number(v) + ")";
      if (v > kMaxDurationS) return "must be at most " + format_number(kMaxDurationS) + " s (got " + format_number(v) + ")";
      return "";
    case KeyCheck::wheel_speed:
      if (v < 0 || v > hal::kMaxWheelSpeedCmS)
        return "must be between 0 and the e-puck's top wheel speed " + format_number(hal::kMaxWheelSpeedCmS) +
               " cm/s (got " + format_number(v) + ")";
      return "";
    case KeyCheck::turn_speed:
      if (!(v > 0) || v > hal::kMaxWheelSpeedCmS)
        return "must be greater than 0 and at most the e-puck's top wheel speed " +
               format_number(hal::kMaxWheelSpeedCmS) + " cm/s (got " + format_number(v) + ")";
      return "";
    case KeyCheck::probability:
      if (v < 0 || v > 1) return "must be a probability between 0 and 1 (got " + format_number(v) + ")";
      return "";
    case KeyCheck::non_negative:
      if (v < 0) return "must not be negative (got " + format_number(v) + ")";
      return "";
    case KeyCheck::turn_steps:
      if (v < 1 || v > kMaxTurnSteps)
        return "must be between 1 and " + std::to_string(kMaxTurnSteps) + " steps (got " + format_number(v) + ")";
      return "";
    case KeyCheck::target_sequences:
      if (v < 1 || v > kMaxTargetSequences)
        return "must be between 1 and " + std::to_string(kMaxTargetSequences) + " sequences (got " +
               format_number(v) + ")";
      return "";
    case KeyCheck::none:
    case KeyCheck::name:
    case KeyCheck::controller_type:
    case KeyCheck::experiment_variant:
      return "";
  }
  return "";
}

std::string check_text(KeyCheck c, const std::string& s) {
  if (c == KeyCheck::name) {
    if (s.empty() || s.size() > 100 || s.front() == '.')
      return "must be 1 to 100 characters and not start with '.' (got \"" + s + "\")";
    for (const char ch : s) {
      const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                      ch == '_' || ch == '-' || ch == '.';
      if (!ok) return "may only hold letters, digits, '_', '-' and '.', as it names the output files (got \"" + s + "\")";
    }
  }
  if (c == KeyCheck::controller_type && s != "random_walk" && s != "mark1" && s != "mark2")
    return "unknown controller \"" + s + "\" (known: \"random_walk\", \"mark1\", \"mark2\")";
  if (c == KeyCheck::experiment_variant && s != "none" && s != "mark1" && s != "mark2")
    return "unknown experiment variant \"" + s + "\" (known: \"none\", \"mark1\", \"mark2\")";
  return "";
}

}  // namespace

std::span<const KeySpec> config_keys() { return kKeys; }

const KeySpec* find_key(std::string_view dotted) {
  for (const auto& k : kKeys)
    if (k.key == dotted) return &k;
  return nullptr;
}

std::span<const std::string_view> config_tables() { return kTables; }
std::span<const std::string_view> patch_keys() { return kPatchKeys; }

std::string_view kind_description(KeyKind k) {
  switch (k) {
    case KeyKind::boolean: return "a boolean (true or false)";
    case KeyKind::integer: return "an integer";
    case KeyKind::seed: return "a non-negative integer";
    case KeyKind::real: return "a number";
    case KeyKind::text: return "a string";
    case KeyKind::colour: return "a colour name (a string)";
    case KeyKind::colour_list: return "an array of colour names";
  }
  return "?";
}

std::string colour_names() {
  std::string out;
  for (int i = 0; i < hal::kColourCount; ++i) {
    if (i) out += ", ";
    out += hal::colour_name(static_cast<hal::Colour>(i));
  }
  return out;
}

KeyValue get_value(const Experiment& e, const KeySpec& spec) {
  // The accessors hand out mutable references; reading through them does not
  // modify `e`.
  auto& m = const_cast<Experiment&>(e);
  return std::visit(
      [&](auto f) -> KeyValue {
        const auto& v = f(m);
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, int>) return static_cast<std::int64_t>(v);
        else if constexpr (std::is_same_v<T, std::uint64_t>) {
          // Above TOML's integer range: a decimal string (see apply_node).
          if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return std::to_string(v);
          return static_cast<std::int64_t>(v);
        }
        else return v;
      },
      spec.field);
}

std::string set_value(Experiment& e, const KeySpec& spec, const KeyValue& v) {
  return std::visit(
      [&](auto f) -> std::string {
        auto& dst = f(e);
        using T = std::decay_t<decltype(dst)>;
        if constexpr (std::is_same_v<T, std::uint64_t>) {
          if (const auto* s = std::get_if<std::string>(&v)) {
            std::uint64_t u = 0;
            const char* end = s->data() + s->size();
            const auto r = std::from_chars(s->data(), end, u);
            if (s->empty() || r.ec != std::errc() || r.ptr != end)
              return "expected a non-negative integer below 2^64 (as an integer or a decimal string), got \"" + *s + "\"";
            dst = u;
            return std::string();
          }
        }
        if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
          const auto* i = std::get_if<std::int64_t>(&v);
          if (!i) return std::string("expected ") + std::string(kind_description(spec.kind));
          if constexpr (std::is_same_v<T, int>) {
            if (*i < std::numeric_limits<int>::min() || *i > std::numeric_limits<int>::max())
              return "integer " + std::to_string(*i) + " is out of range";
          } else {
            if (*i < 0) return "must not be negative (got " + std::to_string(*i) + ")";
          }
          if (auto msg = check_number(spec.check, static_cast<double>(*i)); !msg.empty()) return msg;
          dst = static_cast<T>(*i);
        } else if constexpr (std::is_same_v<T, double>) {
          const auto* d = std::get_if<double>(&v);
          if (!d) return std::string("expected ") + std::string(kind_description(spec.kind));
          if (!std::isfinite(*d)) return "must be a finite number (got " + format_number(*d) + ")";
          if (auto msg = check_number(spec.check, *d); !msg.empty()) return msg;
          dst = *d;
        } else if constexpr (std::is_same_v<T, std::string>) {
          const auto* s = std::get_if<std::string>(&v);
          if (!s) return std::string("expected ") + std::string(kind_description(spec.kind));
          if (auto msg = check_text(spec.check, *s); !msg.empty()) return msg;
          dst = *s;
        } else {
          const auto* x = std::get_if<T>(&v);
          if (!x) return std::string("expected ") + std::string(kind_description(spec.kind));
          dst = *x;
        }
        return "";
      },
      spec.field);
}

}  // namespace tsswarm::app
