#pragma once
// C++ views of the TAM <-> coordinator messages (the payload of XBee
// transmit requests and receive packets). The layout is the shared C99
// header protocol/include/tsswarm/protocol/tam_coord.h, used by the TAM
// firmware too; this file only converts.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "tsswarm/hal/colour.hpp"

namespace tsswarm::coordinator {

struct TamStateReport {
  hal::Rgb8 leds{0, 0, 0};     // the LED colour as set
  bool robot_present = false;  // the light barriers' filtered verdict
  std::uint16_t battery_mv = 0;
  std::uint8_t last_byte = 0;   // the last byte received from the robot
  std::uint8_t byte_count = 0;  // bytes received from the robot since boot, mod 256
  bool extended = false;        // the 10-byte form (with byte_count and flags)
  bool boot = false;            // the TAM has had no command since it reset
  bool battery_low = false;
};

// nullopt: not a CURRENT_STATE message, or a malformed one.
std::optional<TamStateReport> parse_state_report(std::span<const std::uint8_t> payload);
// What is wrong with a message ("" if it is well formed), for the notebook.
std::string message_error(std::span<const std::uint8_t> payload);
std::vector<std::uint8_t> set_leds_message(hal::Rgb8 c);
// The byte the TAM repeats to the robot; nullopt = silent.
std::vector<std::uint8_t> write_robot_message(std::optional<std::uint8_t> b);
std::vector<std::uint8_t> shutdown_message();

inline bool same_rgb(hal::Rgb8 a, hal::Rgb8 b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

}  // namespace tsswarm::coordinator
