#pragma once
// An experiment over a set of TAMs: it reacts to what the TAMs report (a
// robot entered or left a booth, a byte came from the robot inside) and
// commands them through a TamPort given to it at construction.
//
// Time is always injected, in seconds since the start of the run (the
// simulator's step time, or the coordinator's own clock): an experiment never
// reads a clock. Events of one instant are delivered in the order left,
// entered, bytes, and step(t) comes last.
#include <cstdint>

namespace tsswarm::experiment {

class Experiment {
 public:
  virtual ~Experiment() = default;
  // Starts a run over TAMs 0..tam_count-1: draws whatever the run keeps
  // secret from `seed` and sets the TAMs up (LEDs, silence). Calling it again
  // starts a new run. Throws std::invalid_argument if the experiment cannot
  // use `tam_count` TAMs.
  virtual void init(std::uint64_t seed, int tam_count) = 0;
  // The light barrier of TAM `tam` now reports a robot inside / no robot.
  virtual void on_robot_entered(int tam, double t_s) = 0;
  virtual void on_robot_left(int tam, double t_s) = 0;
  // Byte `b` received from the robot inside TAM `tam`.
  virtual void on_byte(int tam, std::uint8_t b, double t_s) = 0;
  // Once per cycle of the caller's loop, after that instant's events.
  virtual void step(double t_s) = 0;
  // The run has reached its goal; the caller may stop.
  virtual bool finished() const = 0;
};

}  // namespace tsswarm::experiment
