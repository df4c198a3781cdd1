#pragma once
// Binds a TAM experiment (experiment/) to the simulated TAMs of a sim::World:
// the simulator's counterpart of the XBee coordinator. It is the TamPort the
// experiment commands (LED colours and the byte repeated to the robot go to
// World::set_tam_colour / set_tam_byte), and after each world step it turns
// what the TAMs saw into the experiment's events:
//
//   World::tam(k).occupant changed      -> on_robot_left / on_robot_entered
//   World::take_tam_bytes(k)            -> on_byte, oldest first
//   then                                   experiment.step(world time)
//
// It lives in the app, not in sim-hal, because it names the experiment layer
// and a concrete world together (the app is the composition root); sim-hal
// stays a pure hal back-end that knows nothing of experiments. The
// experiment sees only "a robot is inside", as the real light barrier
// reports it, never which robot.
#include <cstdint>
#include <optional>
#include <vector>

#include "tsswarm/experiment/experiment.hpp"
#include "tsswarm/experiment/tam_port.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

class SimTamBinding final : public experiment::TamPort {
 public:
  explicit SimTamBinding(sim::World& w) : world_(w) {}

  // Starts `e` (whose TamPort must be this binding): e.init(seed, number of
  // TAMs), then reports the robots already inside a TAM as entered.
  void attach(experiment::Experiment& e, std::uint64_t seed);
  // After each World::step(): events, bytes, experiment.step(t).
  void step();

  void set_colour(int tam, hal::Colour c) override { world_.set_tam_colour(tam, c); }
  void set_robot_byte(int tam, std::optional<std::uint8_t> b) override { world_.set_tam_byte(tam, b); }

 private:
  void report_occupancy(double t_s);

  sim::World& world_;
  experiment::Experiment* exp_ = nullptr;
  std::vector<int> occupant_;  // the occupant last reported, per TAM (-1 = none)
};

}  // namespace tsswarm::app
