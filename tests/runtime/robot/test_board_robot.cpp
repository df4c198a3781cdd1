// The composition root in-process: BoardRobot built from a configuration
// against the firmware peer (real firmware/pic logic on a pty), the I2C model
// bench (real firmware/rab logic behind a UNIX socket) and a folder of camera
// frames; the runtime stepped by hand (no clock). Faults: a silent dsPIC (the
// wheels held at 0 on the host side, the link degraded, recovery with a new
// handshake) and a camera that disappears and comes back.
#include <filesystem>
#include <functional>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "pic_peer.hpp"
#include "render.hpp"
#include "tsswarm/lb/link/link_hal.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"
#include "tsswarm/runtime/i2c/model_bench.hpp"
#include "tsswarm/runtime/robot/board_robot.hpp"
#include "tsswarm/runtime/robot/config.hpp"
#include "tsswarm/runtime/robot/runtime.hpp"

namespace hal = tsswarm::hal;
namespace rr = tsswarm::runtime::robot;
namespace i2c = tsswarm::runtime::i2c;
namespace cam = tsswarm::runtime::camera;

namespace {

// Drives forward at 6 cm/s and shows green.
struct Forward final : hal::Controller {
  hal::RobotDevices d;
  explicit Forward(const hal::RobotDevices& dd) : d(dd) {}
  void step() override {
    d.wheels.set_speed_cm_s(6, 6);
    d.rgb_leds.set_all(hal::Colour::green);
    d.rab_tx.send_all({d.robot_id, 1, 2, 3});
  }
};

struct Rig {
  std::filesystem::path dir;
  tsswarm::lb::test::PicPeer peer;
  std::unique_ptr<i2c::ModelBench> bench;
  std::ostringstream log_text;
  rr::Log log{log_text};
  std::unique_ptr<rr::BoardRobot> board;
  std::unique_ptr<rr::Runtime> rt;
  std::unique_ptr<Forward> ctl;

  // camera_source: "files" (the folder), or "opencv" (the same PPM frame read
  // through OpenCV as an image sequence; host builds with OpenCV videoio).
  explicit Rig(const std::string& camera_source = "files") {
    dir = std::filesystem::temp_directory_path() / ("tsswarm-board-robot-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "frames");
    write_frames();
    i2c::ModelBenchConfig bc;
    bc.socket_path = (dir / "i2c.sock").string();
    bench = std::make_unique<i2c::ModelBench>(bc);
    bench->start();
    const auto cfg = rr::parse_config("[robot]\nid = 4\nperiod_ms = 25\n[i2c]\nbus = \"unix:" + bc.socket_path +
                                          "\"\n[link]\ndevice = \"" + peer.device_path() +
                                          "\"\ntimeout_ms = 60\n[camera]\nsource = \"" + camera_source +
                                          "\"\ndevice = \"" +
                                          (camera_source == "opencv" ? (dir / "frames" / "f%d.ppm").string()
                                                                     : (dir / "frames").string()) +
                                          "\"\n",
                                      "board-robot.toml");
    board = std::make_unique<rr::BoardRobot>(cfg, 4, log);
    rt = std::make_unique<rr::Runtime>(board->loop_devices(), board->raw_wheels(), log);
    ctl = std::make_unique<Forward>(board->devices(rt->health(), rt->clock()));
    rt->set_controller(ctl.get());
  }
  ~Rig() {
    board->safe_stop();
    bench->stop();
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  void write_frames() {
    const cam::CameraCalibration cal = cam::default_calibration();
    hal::RandomStream rng(5);
    auto f = cam::testing::floor_frame(cal, rng);
    const std::vector<hal::Blob> scene = {{hal::Colour::yellow, 18.0, 0.4}};
    cam::testing::render_blobs(f, cal, scene, rng);
    cam::write_ppm((dir / "frames" / "f0.ppm").string(), f);
  }
  // Steps until pred() (bounded); true if it held.
  bool step_until(const std::function<bool()>& pred, int max_steps) {
    for (int i = 0; i < max_steps; ++i) {
      rt->step();
      if (pred()) return true;
    }
    return false;
  }
};

}  // namespace

TEST(RobotBoard, ComposedRobotDrivesAndStopsEverythingAtTheEnd) {
  Rig r;
  ASSERT_TRUE(r.peer.wait_until([](const auto& s) { return s.started; }, 5000)) << r.log_text.str();
  ASSERT_TRUE(r.step_until([&] { return r.peer.state().out.left_sps > 0; }, 40)) << r.log_text.str();
  EXPECT_EQ(r.peer.state().out.left_sps, tsswarm::lb::wheel_cm_s_to_steps_s(6.0));
  EXPECT_FALSE(r.rt->health().any_degraded()) << r.rt->status_line();
  const auto leds = r.bench->leds().leds();
  EXPECT_EQ(leds[0][1], 255) << "green";
  // The RAB emitter thread requests the frame within its 20 ms tick; the
  // board model's air (real time) sends it.
  EXPECT_TRUE(r.step_until([&] { return r.bench->frames_emitted() > 0; }, 100));
  EXPECT_EQ(r.bench->last_emitted_data() & 0xFFu, 4u) << "DATA[0] = robot ID";

  r.rt->safe_stop();
  ASSERT_TRUE(r.peer.wait_until([](const auto& s) { return !s.started && s.out.left_sps == 0; }, 5000));
  EXPECT_EQ(r.peer.state().out.right_sps, 0);
  EXPECT_EQ(r.peer.state().out.ring_leds, 0);
  const auto dark = r.bench->leds().leds();
  for (const auto& led : dark) EXPECT_EQ(led, (std::array<std::uint8_t, 3>{0, 0, 0}));
}

TEST(RobotBoard, SilentDspicHoldsTheWheelsAndRecovers) {
  Rig r;
  ASSERT_TRUE(r.step_until([&] { return r.peer.state().out.left_sps > 0; }, 40)) << r.log_text.str();
  r.peer.set_silent(true);
  ASSERT_TRUE(r.step_until([&] { return r.rt->health().degraded(hal::Device::dspic_link); }, 20));
  // Host side: the wheels driver holds 0 and no ACTUATOR leaves while degraded.
  EXPECT_DOUBLE_EQ(r.board->raw_wheels()->commanded_cm_s().left_cm_s, 0.0);
  EXPECT_NE(r.log_text.str().find("dspic_link degraded"), std::string::npos) << r.log_text.str();
  const auto actuators = r.peer.state().actuator_frames;
  for (int i = 0; i < 3; ++i) r.rt->step();
  EXPECT_EQ(r.peer.state().actuator_frames, actuators);
  r.peer.set_silent(false);
  ASSERT_TRUE(r.step_until([&] { return !r.rt->health().degraded(hal::Device::dspic_link); }, 60))
      << r.log_text.str();
  ASSERT_TRUE(r.step_until([&] { return r.peer.state().out.left_sps > 0; }, 20));
  EXPECT_NE(r.log_text.str().find("dspic_link recovered"), std::string::npos);
}

TEST(RobotBoard, CameraThatDisappearsIsDegradedThenRecovers) {
  Rig r;
  ASSERT_TRUE(r.step_until([&] { return !r.rt->health().degraded(hal::Device::camera); }, 5));
  std::filesystem::remove_all(r.dir / "frames");
  ASSERT_TRUE(r.step_until([&] { return r.rt->health().degraded(hal::Device::camera); }, 5));
  EXPECT_NE(r.log_text.str().find("camera degraded"), std::string::npos) << r.log_text.str();
  std::filesystem::create_directories(r.dir / "frames");
  r.write_frames();
  ASSERT_TRUE(r.step_until([&] { return !r.rt->health().degraded(hal::Device::camera); }, 30)) << r.log_text.str();
  EXPECT_NE(r.log_text.str().find("camera recovered"), std::string::npos);
}

#if defined(TSSWARM_CAMERA_HAVE_OPENCV) && TSSWARM_CAMERA_HAVE_OPENCV
// camera.source = "opencv": the composition root builds OpenCvFrameSource; the
// controller sees the rendered yellow LED (18 cm, 0.4 rad); removing the
// frames degrades the camera and putting them back recovers it.
TEST(RobotBoard, OpenCvCameraSourceSeesTheFrameAndRecovers) {
  Rig r("opencv");
  ASSERT_TRUE(r.step_until([&] { return !r.rt->health().degraded(hal::Device::camera); }, 5)) << r.log_text.str();
  r.rt->step();
  const auto blobs = r.ctl->d.camera.blobs();
  ASSERT_EQ(blobs.size(), 1u) << r.log_text.str();
  EXPECT_EQ(blobs[0].colour, hal::Colour::yellow);
  EXPECT_NEAR(blobs[0].angle_rad, 0.4, 0.02);
  EXPECT_NEAR(blobs[0].distance_cm, 18.0, 0.02 * 18.0 + 0.2);
  std::filesystem::remove_all(r.dir / "frames");
  ASSERT_TRUE(r.step_until([&] { return r.rt->health().degraded(hal::Device::camera); }, 5));
  EXPECT_NE(r.log_text.str().find("camera degraded"), std::string::npos) << r.log_text.str();
  std::filesystem::create_directories(r.dir / "frames");
  r.write_frames();
  ASSERT_TRUE(r.step_until([&] { return !r.rt->health().degraded(hal::Device::camera); }, 30)) << r.log_text.str();
  EXPECT_NE(r.log_text.str().find("camera recovered"), std::string::npos);
}
#endif
