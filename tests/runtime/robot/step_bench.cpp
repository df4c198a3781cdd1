// tsswarm-robot-step-bench: the robot runtime's control step (sense snapshot
// hand-over + guards + the Mark I controller + act hand-over) on realistic
// inputs, as a callgrind subject (docs/performance.md, "Robot runtime:
// control step").
//
//   tsswarm-robot-step-bench [EXPERIMENT_FILE] [WARMUP_STEPS] [STEPS]
//
// 1. Records: runs the experiment (default experiments/mark1-3.toml: 20
//    robots, 3 TAMs, realistic noise) in the simulator for WARMUP_STEPS, then
//    records STEPS steps of the sensor readings of the robot that hears the
//    most RAB packets (proximity, RAB packets, camera blobs, ground, TAM bytes).
// 2. Replays: a fresh Mark1Controller on the robot runtime (Runtime, guards,
//    LoopDevices whose sense() copies the recorded snapshot in, as the real
//    drivers publish theirs) runs STEPS steps in replay_steps(), the function
//    to count:
//      valgrind --tool=callgrind --toggle-collect='*replay_steps*'
//               build/host/tests/runtime/robot/tsswarm-robot-step-bench
// Prints the inputs' averages so the numbers can be put in context. Reads no
// clock.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fake_devices.hpp"
#include "tsswarm/app/experiment.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/tam_experiment_run.hpp"
#include "tsswarm/controller/mark1_controller.hpp"
#include "tsswarm/runtime/robot/guards.hpp"
#include "tsswarm/runtime/robot/runtime.hpp"
#include "tsswarm/sim/world.hpp"

namespace hal = tsswarm::hal;
namespace rr = tsswarm::runtime::robot;
using tsswarm::testing::FakeRobot;

namespace {

struct Snapshot {
  std::array<double, hal::kProximityCount> proximity{};
  std::vector<hal::RabPacket> rab;
  std::vector<hal::Blob> blobs;
  std::array<double, 3> ground{};
  std::vector<std::uint8_t> tam_in;
};

// One LoopDevice per recorded stream; sense() copies this step's snapshot
// into the fake hal device (what a driver's sense() does with its buffers).
struct Replay {
  const std::vector<Snapshot>& steps;
  FakeRobot& robot;
  std::size_t k = 0;
  const Snapshot& now() const { return steps[k % steps.size()]; }
};

struct LinkReplay final : rr::LoopDevice {
  Replay& r;
  explicit LinkReplay(Replay& rr_) : r(rr_) {}
  hal::Device id() const override { return hal::Device::dspic_link; }
  void sense() override {
    r.robot.proximity.values = r.now().proximity;
    r.robot.tam.in = r.now().tam_in;
  }
  void act() override { r.robot.tam.sent.clear(); }
  void safe_stop() noexcept override {}
  bool degraded() const override { return false; }
};
struct RabReplay final : rr::LoopDevice {
  Replay& r;
  explicit RabReplay(Replay& rr_) : r(rr_) {}
  hal::Device id() const override { return hal::Device::rab; }
  void sense() override { r.robot.rab_rx.pk = r.now().rab; }
  void act() override {}
  void safe_stop() noexcept override {}
  bool degraded() const override { return false; }
};
struct GroundReplay final : rr::LoopDevice {
  Replay& r;
  explicit GroundReplay(Replay& rr_) : r(rr_) {}
  hal::Device id() const override { return hal::Device::ground; }
  void sense() override { r.robot.ground.v = r.now().ground; }
  void act() override {}
  void safe_stop() noexcept override {}
  bool degraded() const override { return false; }
};
struct CameraReplay final : rr::LoopDevice {
  Replay& r;
  explicit CameraReplay(Replay& rr_) : r(rr_) {}
  hal::Device id() const override { return hal::Device::camera; }
  void sense() override { r.robot.camera.b = r.now().blobs; }
  void act() override { ++r.k; }  // the last device of the step moves the replay on
  void safe_stop() noexcept override {}
  bool degraded() const override { return false; }
};

// The counted part: STEPS runtime steps.
__attribute__((noinline)) void replay_steps(rr::Runtime& rt, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) rt.step();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : std::string(TSSWARM_SOURCE_DIR) + "/experiments/mark1-3.toml";
  const long warmup = argc > 2 ? std::atol(argv[2]) : 6000;
  const long steps = argc > 3 ? std::atol(argv[3]) : 1000;
  if (warmup < 0 || steps <= 0) {
    std::fprintf(stderr, "usage: tsswarm-robot-step-bench [EXPERIMENT_FILE] [WARMUP_STEPS >= 0] [STEPS > 0]\n");
    return 2;
  }

  // 1. Record.
  const auto e = tsswarm::app::parse_experiment_file(file);
  tsswarm::sim::World w(e.world);
  tsswarm::controller::Mark1Params params = e.mark1;
  params.tasks = tsswarm::app::tam_count(e);
  w.attach_controllers([&](const hal::RobotDevices& dev, int) {
    return std::make_unique<tsswarm::controller::Mark1Controller>(dev, params);
  });
  auto tams = tsswarm::app::TamExperimentRun::create(w, e);
  auto world_step = [&] {
    w.step();
    if (tams) tams->step();
  };
  for (long i = 0; i < warmup; ++i) world_step();
  // The busiest robot over a short window.
  std::vector<std::size_t> heard(static_cast<std::size_t>(w.robot_count()), 0);
  for (int i = 0; i < 50; ++i) {
    world_step();
    for (int r = 0; r < w.robot_count(); ++r) heard[static_cast<std::size_t>(r)] += w.sensing(r).rab.size();
  }
  int robot = 0;
  for (int r = 1; r < w.robot_count(); ++r)
    if (heard[static_cast<std::size_t>(r)] > heard[static_cast<std::size_t>(robot)]) robot = r;
  std::vector<Snapshot> rec;
  double packets = 0, blobs = 0, prox = 0;
  for (long i = 0; i < steps; ++i) {
    world_step();
    const auto& s = w.sensing(robot);
    Snapshot snap;
    for (std::size_t k = 0; k < hal::kProximityCount; ++k) snap.proximity[k] = s.proximity[k].value;
    snap.rab = s.rab;
    snap.blobs = s.blobs;
    snap.ground = s.ground;
    snap.tam_in = s.tam_in;
    packets += static_cast<double>(snap.rab.size());
    blobs += static_cast<double>(snap.blobs.size());
    for (double v : snap.proximity) prox += v > 0.05 ? 1.0 : 0.0;
    rec.push_back(std::move(snap));
  }

  // 2. Replay on the runtime.
  FakeRobot fake(static_cast<std::uint8_t>(robot), 99);
  Replay replay{rec, fake};
  LinkReplay link(replay);
  RabReplay rab(replay);
  GroundReplay ground(replay);
  CameraReplay camera(replay);
  std::ostringstream log_sink;
  rr::Log log(log_sink);
  rr::Runtime rt({&link, &rab, &ground, &camera}, &fake.wheels, log);
  rr::GuardedWheels g_wheels(fake.wheels, rt.health());
  rr::GuardedProximity g_prox(fake.proximity, rt.health());
  rr::GuardedRabSensor g_rab(fake.rab_rx, rt.health());
  rr::GuardedCamera g_cam(fake.camera, rt.health());
  const hal::RobotDevices dev{fake.id, g_wheels, g_prox, fake.rgb, fake.ring, fake.rab_tx, g_rab,
                              g_cam, fake.ground, fake.tam, rt.clock(), fake.rng};
  tsswarm::controller::Mark1Controller controller(dev, params);
  rt.set_controller(&controller);
  replay_steps(rt, static_cast<std::size_t>(steps));

  const double n = static_cast<double>(steps);
  std::printf("robot %d of %s after %ld warm-up steps: %ld steps replayed; per step %.1f RAB packets, %.1f blobs, "
              "%.2f proximity sensors > 0.05; final role %s\n",
              robot, file.c_str(), warmup, steps, packets / n, blobs / n, prox / n,
              tsswarm::controller::role_name(controller.role()));
  return 0;
}
