// The robot configuration file: defaults, every table, errors naming the
// file and the key, the robot ID from the host name or a file.
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tsswarm/runtime/robot/config.hpp"

namespace rr = tsswarm::runtime::robot;

namespace {

// Expects parse_config(text) to throw a ConfigError whose key is `key` and
// whose message contains `part`.
void expect_error(const std::string& text, const std::string& key, const std::string& part) {
  try {
    (void)rr::parse_config(text, "robot.toml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("robot.toml", 0), 0u) << e.what();
  }
}

}  // namespace

TEST(RobotConfig, DefaultsAreTheRealRobot) {
  const auto c = rr::parse_config("", "empty.toml");
  EXPECT_EQ(c.controller_type, "mark1");
  EXPECT_EQ(c.tasks, 3);
  EXPECT_EQ(c.period_ms, 100);
  EXPECT_EQ(c.i2c_bus, "/dev/i2c-3");
  EXPECT_EQ(rr::bus_spec(c, c.rab), "/dev/i2c-3");
  EXPECT_EQ(c.rab.address, 0x20);
  EXPECT_EQ(c.ground.address, 0x60);
  EXPECT_EQ(c.rgb_leds.address, 0x61);
  EXPECT_EQ(c.link.transport, "serial");
  EXPECT_EQ(c.link.baud, 115200);
  EXPECT_EQ(c.camera.device, "/dev/video1");
  EXPECT_EQ(c.id, "hostname");
}

TEST(RobotConfig, ReadsEveryTable) {
  const auto c = rr::parse_config(R"(
[robot]
id = 7
seed = 42
max_steps = 30
log_every_steps = 5
period_ms = 100
[controller]
type = "random_walk"
speed_cm_s = 6.5
led = "cyan"
max_turn_steps = 4
[mark1]
follow_distance_cm = 12
link_close_gaps_when_established = false
[i2c]
bus = "unix:/tmp/x.sock"
[rab]
calibration = "/etc/tsswarm/rab.toml"
tx_power = 0
[ground]
bus = 2
[rgb_leds]
enabled = false
[link]
transport = "can"
device = "can0"
[camera]
source = "files"
device = "/tmp/frames"
)",
                                  "full.toml");
  EXPECT_EQ(c.id, "7");
  EXPECT_EQ(c.seed, 42u);
  EXPECT_EQ(c.max_steps, 30u);
  EXPECT_EQ(c.controller_type, "random_walk");
  EXPECT_DOUBLE_EQ(c.walk.speed_cm_s, 6.5);
  EXPECT_EQ(c.walk.led, tsswarm::hal::Colour::cyan);
  EXPECT_EQ(c.walk.max_turn_steps, 4);
  EXPECT_DOUBLE_EQ(c.mark1.follow_distance_cm, 12.0);
  EXPECT_FALSE(c.mark1.link_close_gaps_when_established);
  EXPECT_EQ(rr::bus_spec(c, c.rab), "unix:/tmp/x.sock");
  EXPECT_EQ(rr::bus_spec(c, c.ground), "2");
  EXPECT_EQ(c.rab.calibration, "/etc/tsswarm/rab.toml");
  EXPECT_EQ(c.rab_tx_power, 0);
  EXPECT_FALSE(c.rgb_leds.enabled);
  EXPECT_EQ(c.link.transport, "can");
  EXPECT_EQ(c.camera.source, "files");
}

TEST(RobotConfig, Mark2IsTheSameControllerWithItsVariant) {
  const auto c = rr::parse_config(R"([controller]
type = "mark2"
tasks = 4
[mark2]
branch_contact_cm = 18.0
)",
                                  "m2.toml");
  EXPECT_EQ(c.controller_type, "mark2");
  EXPECT_EQ(c.mark1.variant, tsswarm::controller::Variant::mark2);
  EXPECT_EQ(c.mark1.tasks, 4);
  EXPECT_DOUBLE_EQ(c.mark1.branch_contact_cm, 18.0);
}

TEST(RobotConfig, ErrorsNameTheFileAndTheKey) {
  expect_error("[robot]\nspeed = 3\n", "robot.speed", "unknown key");
  expect_error("[wheels]\nx = 1\n", "wheels", "unknown table");
  expect_error("[controller]\ntype = \"mark3\"\n", "controller.type", "\"mark1\", \"mark2\" or \"random_walk\"");
  expect_error("[controller]\ntasks = 9\n", "controller.tasks", "3..7");
  expect_error("[mark1]\nspeed_cm_s = 20.0\n", "mark1.speed_cm_s", "cm/s");
  expect_error("[mark1]\ninhibition_leave_probability = 1.5\n", "mark1.inhibition_leave_probability",
               "probability");
  expect_error("[mark1]\nfollow_gain = \"high\"\n", "mark1.follow_gain", "must be a number");
  expect_error("[robot]\nperiod_ms = 2.5\n", "robot.period_ms", "must be an integer");
  expect_error("[robot]\nid = 300\n", "robot.id", "0..255");
  expect_error("[robot]\nid = \"me\"\n", "robot.id", "\"hostname\", \"file\"");
  expect_error("[robot]\nseed = -1\n", "robot.seed", ">= 0");
  expect_error("[rab]\naddress = 200\n", "rab.address", "7-bit");
  expect_error("[i2c]\nbus = \"\"\n", "i2c.bus", "bus spec");
  expect_error("[i2c]\nbus = \"unix:\"\n", "i2c.bus", "socket path");
  expect_error("[link]\ntransport = \"usb\"\n", "link.transport", "\"serial\" or \"can\"");
  expect_error("[camera]\nsource = \"gst\"\n", "camera.source", "\"v4l2\" or \"files\"");
  expect_error("[controller]\nled = \"pink\"\n", "controller.led", "not a colour");
  expect_error("robot = 3\n", "robot", "must be a table");
}

// camera.source = "opencv": accepted where the OpenCV videoio source is built
// (host builds with OpenCV), a clear error elsewhere (the overo build).
TEST(RobotConfig, TheOpenCvCameraSourceNeedsABuildWithVideoio) {
  const std::string text = "[camera]\nsource = \"opencv\"\ndevice = \"/dev/video0\"\n";
  if (rr::opencv_camera_available()) {
    const rr::RobotConfig c = rr::parse_config(text, "robot.toml");
    EXPECT_EQ(c.camera.source, "opencv");
    EXPECT_EQ(c.camera.device, "/dev/video0");
  } else {
    expect_error(text, "camera.source", "camera.source = opencv needs a build with OpenCV videoio");
  }
#if defined(__arm__)
  EXPECT_FALSE(rr::opencv_camera_available()) << "the armhf build has no OpenCV videoio";
#endif
}

TEST(RobotConfig, ErrorCarriesTheLineOfTheKey) {
  try {
    (void)rr::parse_config("[robot]\nseed = 1\n\n[link]\nbaud = 12\n", "robot.toml");
    FAIL();
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.origin(), "robot.toml:5:8");
    EXPECT_EQ(e.key(), "link.baud");
  }
}

TEST(RobotConfig, SyntaxErrorNamesTheLine) {
  try {
    (void)rr::parse_config("[robot]\nseed = = 1\n", "bad.toml");
    FAIL();
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.origin().rfind("bad.toml:2:", 0), 0u) << e.what();
    EXPECT_EQ(e.key(), "(syntax)");
  }
}

TEST(RobotConfig, MissingFileIsAnError) {
  try {
    (void)rr::load_config("/nonexistent/robot.toml");
    FAIL();
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.origin(), "/nonexistent/robot.toml");
    EXPECT_NE(std::string(e.what()).find("cannot be read"), std::string::npos);
  }
}

TEST(RobotId, FromTheHostName) {
  const auto c = rr::parse_config("", "r.toml");
  EXPECT_EQ(rr::resolve_robot_id(c, "epuck-07"), 7);
  EXPECT_EQ(rr::resolve_robot_id(c, "overo12"), 12);
  EXPECT_EQ(rr::trailing_number("epuck"), std::nullopt);
  try {
    (void)rr::resolve_robot_id(c, "overo");
    FAIL();
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.key(), "robot.id");
    EXPECT_NE(std::string(e.what()).find("\"overo\""), std::string::npos);
  }
  EXPECT_THROW((void)rr::resolve_robot_id(c, "epuck-300"), rr::ConfigError);
}

TEST(RobotId, FromAFileOrANumber) {
  const std::string path = ::testing::TempDir() + "robot-id-test";
  {
    std::ofstream f(path);
    f << " 23 \n";
  }
  auto c = rr::parse_config("[robot]\nid = \"file\"\nid_file = \"" + path + "\"\n", "r.toml");
  EXPECT_EQ(rr::resolve_robot_id(c, "ignored"), 23);
  {
    std::ofstream f(path);
    f << "twelve\n";
  }
  EXPECT_THROW((void)rr::resolve_robot_id(c, "x"), rr::ConfigError);
  std::remove(path.c_str());
  try {
    (void)rr::resolve_robot_id(c, "x");
    FAIL();
  } catch (const rr::ConfigError& e) {
    EXPECT_EQ(e.key(), "robot.id_file");
  }
  c = rr::parse_config("[robot]\nid = 5\n", "r.toml");
  EXPECT_EQ(rr::resolve_robot_id(c, "epuck-9"), 5);
}
