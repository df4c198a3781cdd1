#pragma once
// The keys of an experiment file: one table shared by the file parser, the
// command-line overrides (--set KEY=VALUE) and the resolved-config dumps, so
// the three cannot drift apart. The [[ground.patch]] array of tables is the
// one structured value and is handled by the parser itself (patch_keys()).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tsswarm/app/experiment.hpp"
#include "tsswarm/hal/colour.hpp"

namespace tsswarm::app {

// How a value is written in TOML. `real` also accepts an integer; `integer`
// and `seed` reject a float.
enum class KeyKind { boolean, integer, seed, real, text, colour, colour_list };

// Value checks done by the app. Keys of the world itself are checked by
// sim::validate (check = none here).
enum class KeyCheck {
  none,
  duration,        // > 0 and at most kMaxDurationS
  wheel_speed,     // 0 .. hal::kMaxWheelSpeedCmS
  turn_speed,      // > 0 .. hal::kMaxWheelSpeedCmS
  probability,     // 0 .. 1
  non_negative,    // >= 0
  turn_steps,      // 1 .. kMaxTurnSteps
  name,            // usable in a file name: [A-Za-z0-9._-], 1..100 chars, no leading '.'
  controller_type,  // "random_walk", "mark1"
  experiment_variant,  // "none", "mark1"
  target_sequences     // 1 .. kMaxTargetSequences
};

inline constexpr double kMaxDurationS = 1e8;
inline constexpr int kMaxTurnSteps = 1000000;
inline constexpr int kMaxTargetSequences = 1000000;

// A value as a key holds it.
using KeyValue = std::variant<bool, std::int64_t, double, std::string, hal::Colour, std::vector<hal::Colour>>;

// Where a key's value lives in an Experiment.
using KeyField = std::variant<bool& (*)(Experiment&), int& (*)(Experiment&), std::uint64_t& (*)(Experiment&),
                              double& (*)(Experiment&), std::string& (*)(Experiment&),
                              hal::Colour& (*)(Experiment&), std::vector<hal::Colour>& (*)(Experiment&)>;

struct KeySpec {
  std::string_view key;  // dotted: "rab.range_m"; top-level keys have no dot
  KeyKind kind;
  KeyCheck check;
  KeyField field;
};

// Every scalar (and colour-list) key, in the order the docs list them.
std::span<const KeySpec> config_keys();
const KeySpec* find_key(std::string_view dotted);
// The tables an experiment file may hold ("arena", "tam", ...).
std::span<const std::string_view> config_tables();
// The keys of one [[ground.patch]] entry.
std::span<const std::string_view> patch_keys();

// The key's current value in `e`.
KeyValue get_value(const Experiment& e, const KeySpec& spec);
// Checks `v` against the key's kind and its app-level check, then stores it.
// Returns an error message ("" = stored). `v` must already hold the kind's
// alternative (an integer for integer/seed, a double for real, ...).
std::string set_value(Experiment& e, const KeySpec& spec, const KeyValue& v);

// "an integer", "a floating-point number", ... for messages.
std::string_view kind_description(KeyKind k);
// "red, green, ..." for messages.
std::string colour_names();

}  // namespace tsswarm::app
