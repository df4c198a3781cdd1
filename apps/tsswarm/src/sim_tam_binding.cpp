#include "tsswarm/app/sim_tam_binding.hpp"

namespace tsswarm::app {

void SimTamBinding::attach(experiment::Experiment& e, std::uint64_t seed) {
  exp_ = &e;
  occupant_.assign(static_cast<std::size_t>(world_.tam_count()), -1);
  // Bytes sent before the experiment started belong to no dialogue.
  for (int k = 0; k < world_.tam_count(); ++k) (void)world_.take_tam_bytes(k);
  e.init(seed, world_.tam_count());
  report_occupancy(world_.time_s());
}

void SimTamBinding::report_occupancy(double t_s) {
  for (int k = 0; k < world_.tam_count(); ++k) {
    const int now = world_.tam(k).occupant;
    int& before = occupant_[static_cast<std::size_t>(k)];
    if (now == before) continue;
    // A robot swapped for another within one step is a leave and an entry.
    if (before >= 0) exp_->on_robot_left(k, t_s);
    if (now >= 0) exp_->on_robot_entered(k, t_s);
    before = now;
  }
}

void SimTamBinding::step() {
  if (!exp_) return;
  const double t = world_.time_s();
  report_occupancy(t);
  // The world routes a byte to a TAM only from the robot inside it after
  // that step's motion, so these belong to the occupant just reported.
  for (int k = 0; k < world_.tam_count(); ++k)
    for (const std::uint8_t b : world_.take_tam_bytes(k)) exp_->on_byte(k, b, t);
  exp_->step(t);
}

}  // namespace tsswarm::app
