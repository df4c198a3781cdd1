// SimBackend: the conformance situations staged in a sim-hal World.
#include <cmath>
#include <memory>
#include <stdexcept>

#include "conformance_backends.hpp"
#include "tsswarm/sim/world.hpp"

namespace tsswarm::conformance {

namespace {

std::unique_ptr<sim::World> make_world(int robots, double floor = 1.0) {
  sim::WorldConfig cfg;
  cfg.robots = robots;
  cfg.arena.tams = 0;  // no TAM LEDs in the camera
  cfg.seed = 3;
  cfg.ground.floor_reflectance = floor;
  return std::make_unique<sim::World>(cfg);
}

// Robot 0 at the arena centre facing +x; robot 1 (if any) at `rel` in robot
// 0's frame (metres). Robots are moved out of the way first so the poses
// never overlap.
void place(sim::World& w, sim::Vec2 rel, double heading1 = 0.0) {
  if (w.robot_count() > 1) w.set_pose(1, {{0.0, -0.35}, 0.0});
  w.set_pose(0, {{0.0, 0.0}, 0.0});
  if (w.robot_count() > 1) w.set_pose(1, {rel, heading1});
}

sim::Vec2 polar(double r_m, double angle) { return {r_m * std::cos(angle), r_m * std::sin(angle)}; }

}  // namespace

std::vector<hal::RabPacket> SimBackend::rab_from(double range_cm, double bearing_rad, const hal::RabPayload& p) {
  auto w = make_world(2);
  place(*w, polar(range_cm / 100.0, bearing_rad), bearing_rad + 3.14159);
  w->devices(1).rab_tx.send_all(p);
  w->step();  // act: robot 1 starts emitting
  w->step();  // sense: robot 0 receives
  return w->sensing(0).rab;
}

bool SimBackend::send_on_reaches(int emitter, double bearing_rad) {
  auto w = make_world(2);
  place(*w, polar(0.20, bearing_rad));
  w->devices(0).rab_tx.send_on(emitter, {42, 0, 0, 0});
  w->step();
  w->step();
  for (const auto& pk : w->sensing(1).rab)
    if (pk.data[0] == 42) return true;
  return false;
}

Readings SimBackend::proximity_contact(int sensor) {
  auto w = make_world(2);
  // Robot 1's body touches robot 0's at the sensor (centres 7 cm + 0.1 mm apart).
  place(*w, polar(2 * sim::kRobotRadiusM + 1e-4, hal::kProximityAngleRad[static_cast<std::size_t>(sensor)]));
  w->step();
  return w->sensing(0).proximity;
}

Readings SimBackend::proximity_clear() {
  auto w = make_world(1);
  place(*w, {0, 0});
  w->step();
  return w->sensing(0).proximity;
}

std::vector<hal::Blob> SimBackend::blobs_of(hal::Colour c, double distance_cm, double angle_rad) {
  auto w = make_world(2);
  place(*w, polar(distance_cm / 100.0, angle_rad));
  w->devices(1).rgb_leds.set_all(c);
  w->step();
  w->step();
  return w->sensing(0).blobs;
}

hal::Wheels::Speeds SimBackend::wheels(double l, double r) {
  auto w = make_world(1);
  auto d = w->devices(0);
  d.wheels.set_speed_cm_s(l, r);
  return d.wheels.commanded_cm_s();
}

hal::Wheels::Speeds SimBackend::applied_wheels(double l, double r) {
  auto w = make_world(1);
  w->devices(0).wheels.set_speed_cm_s(l, r);
  return {w->actuation(0).left_cm_s, w->actuation(0).right_cm_s};
}

std::array<double, 3> SimBackend::ground(double reflectance) {
  auto w = make_world(1, reflectance);
  place(*w, {0, 0});
  w->step();
  return w->sensing(0).ground;
}

hal::Colour SimBackend::rgb_after(hal::Colour c) {
  auto w = make_world(1);
  w->devices(0).rgb_leds.set_all(c);
  if (w->actuation(0).rgb != c) return hal::Colour::white;  // not what the world shows others
  return w->devices(0).rgb_leds.current();
}

}  // namespace tsswarm::conformance
