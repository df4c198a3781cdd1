#pragma once
// What an experiment can command the TAMs to do. Implemented by each world
// the experiment runs in: the simulator binding (apps/tsswarm) now, the XBee
// coordinator (SET_LEDS, WRITE_ROBOT) later. TAMs are numbered 0..count-1.
#include <cstdint>
#include <optional>

#include "tsswarm/hal/colour.hpp"

namespace tsswarm::experiment {

class TamPort {
 public:
  virtual ~TamPort() = default;
  // All LEDs of TAM `tam` show `c`.
  virtual void set_colour(int tam, hal::Colour c) = 0;
  // The byte TAM `tam` repeats to the robot inside (every 200 ms on the
  // ircom link); nullopt = silent.
  virtual void set_robot_byte(int tam, std::optional<std::uint8_t> b) = 0;
};

}  // namespace tsswarm::experiment
