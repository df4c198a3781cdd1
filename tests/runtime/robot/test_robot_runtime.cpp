// One runtime step over fake loop devices: health transitions logged, the
// wheels stopped while the dsPIC link is degraded (never a stale command),
// guards hide stale data, safe_stop reaches every device, a controller
// built from the configuration.
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "fake_devices.hpp"
#include "tsswarm/runtime/robot/controller_factory.hpp"
#include "tsswarm/runtime/robot/guards.hpp"
#include "tsswarm/runtime/robot/runtime.hpp"

namespace rr = tsswarm::runtime::robot;
namespace hal = tsswarm::hal;
using tsswarm::testing::FakeRobot;

namespace {

struct ScriptedDevice final : rr::LoopDevice {
  hal::Device dev;
  bool bad = false;
  bool throw_in_sense = false;
  int senses = 0, acts = 0, stops = 0;
  explicit ScriptedDevice(hal::Device d) : dev(d) {}
  hal::Device id() const override { return dev; }
  void sense() override {
    ++senses;
    if (throw_in_sense) throw std::runtime_error("/dev/ttyS0: read: Input/output error");
  }
  void act() override { ++acts; }
  void safe_stop() noexcept override { ++stops; }
  bool degraded() const override { return bad; }
  std::string status() const override { return bad ? "no reply for 3 exchanges" : "errors 0"; }
};

// Drives forward at full speed every step.
struct Forward final : hal::Controller {
  hal::Wheels& w;
  explicit Forward(hal::Wheels& ww) : w(ww) {}
  void step() override { w.set_speed_cm_s(8, 8); }
};

}  // namespace

TEST(RobotRuntime, WheelsStopWhileTheLinkIsDegradedAndResumeAfter) {
  FakeRobot fake;
  std::ostringstream out;
  rr::Log log(out);
  ScriptedDevice link(hal::Device::dspic_link), cam(hal::Device::camera);
  rr::Runtime rt({&link, &cam}, &fake.wheels, log);
  rr::GuardedWheels wheels(fake.wheels, rt.health());
  Forward ctl(wheels);
  rt.set_controller(&ctl);

  rt.step();
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 8.0);
  link.bad = true;
  rt.step();
  EXPECT_TRUE(rt.health().degraded(hal::Device::dspic_link));
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 0.0);
  EXPECT_DOUBLE_EQ(fake.wheels.s.right_cm_s, 0.0);
  EXPECT_EQ(wheels.suppressed(), 1u);
  rt.step();
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 0.0);
  link.bad = false;
  rt.step();
  EXPECT_FALSE(rt.health().degraded(hal::Device::dspic_link));
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 8.0);
  EXPECT_EQ(rt.degraded_steps(hal::Device::dspic_link), 2u);
  EXPECT_EQ(rt.clock().step(), 4u);
  EXPECT_EQ(link.senses, 4);
  EXPECT_EQ(link.acts, 4);

  const auto text = out.str();
  EXPECT_NE(text.find("step 1: dspic_link degraded: no reply for 3 exchanges"), std::string::npos) << text;
  EXPECT_NE(text.find("step 3: dspic_link recovered"), std::string::npos) << text;
  EXPECT_EQ(text.find("camera"), std::string::npos) << text;  // healthy devices are not logged
}

TEST(RobotRuntime, ADeviceThatThrowsIsDegradedNotFatal) {
  FakeRobot fake;
  std::ostringstream out;
  rr::Log log(out);
  ScriptedDevice link(hal::Device::dspic_link);
  link.throw_in_sense = true;
  rr::Runtime rt({&link}, &fake.wheels, log);
  fake.wheels.set_speed_cm_s(5, 5);
  rt.step();
  EXPECT_TRUE(rt.health().degraded(hal::Device::dspic_link));
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 0.0);
  EXPECT_NE(out.str().find("Input/output error"), std::string::npos) << out.str();
  EXPECT_EQ(rt.status_line(), "dspic_link DEGRADED (errors 0)");
}

TEST(RobotRuntime, ControllerExceptionStopsTheRobotAndPropagates) {
  FakeRobot fake;
  std::ostringstream out;
  rr::Log log(out);
  ScriptedDevice link(hal::Device::dspic_link), rab(hal::Device::rab);
  rr::Runtime rt({&link, &rab}, &fake.wheels, log);
  struct Boom final : hal::Controller {
    void step() override { throw std::logic_error("bad state"); }
  } boom;
  rt.set_controller(&boom);
  fake.wheels.set_speed_cm_s(5, 5);
  EXPECT_THROW(rt.step(), std::logic_error);
  EXPECT_DOUBLE_EQ(fake.wheels.s.left_cm_s, 0.0);
  EXPECT_EQ(link.stops, 1);
  EXPECT_EQ(rab.stops, 1);
  EXPECT_NE(out.str().find("controller failed: bad state"), std::string::npos);
}

TEST(RobotRuntime, GuardsHideStaleDataOfDegradedDevices) {
  FakeRobot fake;
  rr::HealthBoard h;
  fake.proximity.values.fill(0.9);
  fake.rab_rx.pk.push_back({{1, 2, 3, 4}, 20.0, 0.5});
  fake.camera.b.push_back({hal::Colour::cyan, 15.0, 0.1});
  rr::GuardedProximity prox(fake.proximity, h);
  rr::GuardedRabSensor rab(fake.rab_rx, h);
  rr::GuardedCamera cam(fake.camera, h);
  EXPECT_DOUBLE_EQ(prox.read()[0].value, 0.9);
  EXPECT_EQ(rab.packets().size(), 1u);
  EXPECT_EQ(cam.blobs().size(), 1u);
  h.set(hal::Device::dspic_link, true);
  h.set(hal::Device::rab, true);
  h.set(hal::Device::camera, true);
  EXPECT_TRUE(h.any_degraded());
  for (std::size_t i = 0; i < hal::kProximityCount; ++i) {
    EXPECT_DOUBLE_EQ(prox.read()[i].value, 0.0);
    EXPECT_DOUBLE_EQ(prox.read()[i].angle_rad, hal::kProximityAngleRad[i]);
  }
  EXPECT_TRUE(rab.packets().empty());
  EXPECT_TRUE(cam.blobs().empty());
}

TEST(RobotRuntime, FactoryBuildsTheConfiguredController) {
  FakeRobot fake(4);
  auto cfg = rr::parse_config("[controller]\ntype = \"random_walk\"\nled = \"blue\"\n", "r.toml");
  auto c = rr::make_controller(cfg, fake.devices());
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(fake.rgb.c, hal::Colour::blue);  // the random walk lights its LED at once
  c->step();
  EXPECT_GT(fake.wheels.s.left_cm_s + fake.wheels.s.right_cm_s, -100.0);
  EXPECT_GT(fake.rab_tx.calls, 0);

  cfg = rr::parse_config("[controller]\ntype = \"mark1\"\ntasks = 4\n", "r.toml");
  auto m = rr::make_controller(cfg, fake.devices());
  ASSERT_NE(m, nullptr);
  for (int i = 0; i < 20; ++i) {
    m->step();
    ++fake.clock.n;
  }
  EXPECT_LE(std::abs(fake.wheels.s.left_cm_s), hal::kMaxWheelSpeedCmS);
}
