// Thin C++ wrappers: the message layouts come from tam_coord.h.
#include "tsswarm/coordinator/tam_messages.hpp"

#include "tsswarm/protocol/tam_coord.h"

namespace tsswarm::coordinator {

std::optional<TamStateReport> parse_state_report(std::span<const std::uint8_t> p) {
  if (p.empty() || p.size() > TAM_COORD_MAX_LEN) return std::nullopt;
  tam_state_msg_t v{};
  if (!tam_coord_unpack_state(p.data(), static_cast<std::uint16_t>(p.size()), &v)) return std::nullopt;
  TamStateReport r;
  r.leds = {v.r, v.g, v.b};
  r.robot_present = v.present != 0;
  r.battery_mv = v.battery_mv;
  r.last_byte = v.robot_byte;
  r.byte_count = v.robot_count;
  r.extended = v.extended != 0;
  r.boot = (v.flags & TAM_STATE_FLAG_BOOT) != 0;
  r.battery_low = (v.flags & TAM_STATE_FLAG_BATTERY_LOW) != 0;
  return r;
}

std::string message_error(std::span<const std::uint8_t> p) {
  if (p.size() > TAM_COORD_MAX_LEN) return "too long (" + std::to_string(p.size()) + " bytes)";
  switch (tam_coord_check(p.data(), static_cast<std::uint16_t>(p.size()))) {
    case TAM_COORD_OK: return "";
    case TAM_COORD_EMPTY: return "empty";
    case TAM_COORD_BAD_LENGTH: return "wrong length " + std::to_string(p.size()) + " for type " + std::to_string(p[0]);
    case TAM_COORD_UNKNOWN_TYPE: return "unknown type " + std::to_string(p[0]);
    case TAM_COORD_BAD_FLAGS: return "bad flags";
    default: return "malformed";
  }
}

std::vector<std::uint8_t> set_leds_message(hal::Rgb8 c) {
  std::vector<std::uint8_t> out(TAM_SET_LEDS_LEN);
  out.resize(tam_coord_pack_set_leds(out.data(), c.r, c.g, c.b));
  return out;
}

std::vector<std::uint8_t> write_robot_message(std::optional<std::uint8_t> b) {
  std::vector<std::uint8_t> out(TAM_WRITE_LEN);
  out.resize(b ? tam_coord_pack_write_robot(out.data(), *b) : tam_coord_pack_silence_robot(out.data()));
  return out;
}

std::vector<std::uint8_t> shutdown_message() {
  std::vector<std::uint8_t> out(TAM_SHUTDOWN_LEN);
  out.resize(tam_coord_pack_shutdown(out.data()));
  return out;
}

}  // namespace tsswarm::coordinator
