#pragma once
// What the coordinator knows of each TAM of the experiment: its radio
// address (from discovery), what it was told to show and send (the commanded
// state, re-sent whenever the TAM may have lost it) and what it last
// reported.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsswarm/coordinator/tam_messages.hpp"
#include "tsswarm/hal/colour.hpp"

namespace tsswarm::coordinator {

struct TamRecord {
  int index = 0;
  std::string ni;
  std::optional<std::uint64_t> address;

  // Commanded by the experiment (through TamPort).
  hal::Colour colour = hal::Colour::off;
  std::optional<std::uint8_t> robot_byte;  // nullopt = silent
  // Commands still to be delivered (set on a change, a reboot, a return).
  bool leds_dirty = true, byte_dirty = true;
  bool in_flight = false;     // one transmit per TAM at a time
  double next_try_s = 0;      // after a failed transmit
  double next_poll_s = 0;     // greeting poll (Config::greeting_poll_s)
  int failed_transmits = 0;

  // Reported (CURRENT_STATE).
  std::optional<TamStateReport> last_report;
  double last_heard_s = 0;
  bool online = false;     // heard from within the vanish time
  bool heard_ever = false;
  bool confirmed = false;  // a command was delivered since its last known boot
  int reports = 0;
  int reboots = 0;
  int vanished = 0;
  std::optional<std::uint8_t> byte_count_seen;  // baseline for telling a new robot byte
  std::optional<std::uint8_t> last_byte_seen;   // for 8-byte (original) reports

  // The presence the experiment has been told of.
  bool present_told = false;
};

class TamRegistry {
 public:
  explicit TamRegistry(const std::vector<std::string>& nis);
  int size() const { return static_cast<int>(tams_.size()); }
  TamRecord& at(int k) { return tams_.at(static_cast<std::size_t>(k)); }
  const TamRecord& at(int k) const { return tams_.at(static_cast<std::size_t>(k)); }
  // -1 if no TAM of the experiment has this node identifier / address.
  int by_ni(const std::string& ni) const;
  int by_address(std::uint64_t a) const;
  bool all_discovered() const;
  bool all_reported() const;
  std::vector<TamRecord>& all() { return tams_; }
  const std::vector<TamRecord>& all() const { return tams_; }

 private:
  std::vector<TamRecord> tams_;
};

}  // namespace tsswarm::coordinator
