#pragma once
// A model of a TAM's firmware as the coordinator sees it over the radio
// (tam_coord.h): LEDs, the byte it repeats to the robot, the light barriers'
// verdict, the count of bytes received from the robot, the BOOT flag.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsswarm/protocol/tam_coord.h"

namespace tsswarm::coordinator::test {

struct FakeTam {
  std::uint64_t address = 0;
  std::string ni;
  std::uint8_t r = 0, g = 0, b = 0;
  bool present = false;
  std::uint16_t battery_mv = 3900;
  std::uint8_t last_byte = 0, count = 0;
  bool boot = true;
  bool alive = true;  // false: switched off (nothing delivered, nothing sent)
  std::optional<std::uint8_t> ir_byte;  // what it repeats to the robot
  int set_leds = 0, writes = 0, shutdowns = 0;

  std::vector<std::uint8_t> state() const {
    tam_state_msg_t m{};
    m.r = r;
    m.g = g;
    m.b = b;
    m.present = present ? 1 : 0;
    m.battery_mv = battery_mv;
    m.robot_byte = last_byte;
    m.robot_count = count;
    m.flags = static_cast<std::uint8_t>((boot ? TAM_STATE_FLAG_BOOT : 0) | (ir_byte ? TAM_STATE_FLAG_IR_SENDING : 0));
    std::vector<std::uint8_t> out(TAM_STATE_LEN);
    tam_coord_pack_state(out.data(), &m);
    return out;
  }
  // A message from the coordinator; returns the state it answers with, if any.
  std::optional<std::vector<std::uint8_t>> receive(const std::vector<std::uint8_t>& p) {
    std::uint8_t rgb[3];
    tam_write_msg_t w{};
    const auto len = static_cast<std::uint16_t>(p.size());
    if (tam_coord_unpack_set_leds(p.data(), len, rgb)) {
      r = rgb[0];
      g = rgb[1];
      b = rgb[2];
      boot = false;
      ++set_leds;
      return state();
    }
    if (tam_coord_unpack_write_robot(p.data(), len, &w)) {
      boot = false;
      ++writes;
      ir_byte = w.silence ? std::nullopt : std::optional<std::uint8_t>(w.byte);
      return std::nullopt;
    }
    if (len == 1 && p[0] == TAM_COORD_SHUTDOWN) ++shutdowns;
    return std::nullopt;
  }
  void reboot() {
    r = g = b = 0;
    last_byte = count = 0;
    boot = true;
    ir_byte.reset();
  }
  void robot_sends(std::uint8_t byte) {
    last_byte = byte;
    count = static_cast<std::uint8_t>(count + 1);
  }
};

}  // namespace tsswarm::coordinator::test
