// The camera calibration file: defaults, round trip, and an error naming the
// file and the key for every kind of bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "render.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"

namespace tsswarm::runtime::camera {
namespace {

const char* kGood = R"(
[image]
width = 352
height = 288
[mask]
centre_x_px = 180
centre_y_px = 140.5
radius_px = 130
inner_radius_px = 12
[distance]
alpha_cm = 1.3
beta = 1.04
max_distance_cm = 30
[colours.red]
hue_min_deg = 340
hue_max_deg = 20
sat_min = 0.4
val_min = 0.3
area_min_px = 2
area_max_px = 500
[colours.cyan]
hue_min_deg = 170
hue_max_deg = 190.5
sat_min = 0.5
sat_max = 0.9
val_min = 0.4
val_max = 1
area_min_px = 3
area_max_px = 300
)";

// Parses `text` and returns the error's key ("" if it parsed).
std::string error_key(const std::string& text, std::string* message = nullptr) {
  try {
    parse_calibration(text, "cam.toml");
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.file(), "cam.toml");
    if (message) *message = e.what();
    return e.key();
  }
  return "";
}

TEST(CameraCalibration, ParsesEveryKey) {
  const CameraCalibration c = parse_calibration(kGood, "cam.toml");
  EXPECT_EQ(c.width_px, 352);
  EXPECT_DOUBLE_EQ(c.centre_y_px, 140.5);
  EXPECT_DOUBLE_EQ(c.inner_radius_px, 12);
  EXPECT_DOUBLE_EQ(c.beta, 1.04);
  EXPECT_DOUBLE_EQ(c.max_distance_cm, 30);
  const ColourThreshold& red = c.threshold(hal::Colour::red);
  EXPECT_TRUE(red.enabled);
  EXPECT_DOUBLE_EQ(red.hue_min_deg, 340);
  EXPECT_DOUBLE_EQ(red.sat_max, 1.0);  // default
  EXPECT_EQ(red.area_max_px, 500);
  EXPECT_DOUBLE_EQ(c.threshold(hal::Colour::cyan).sat_max, 0.9);
  // Only the listed colours are detected.
  EXPECT_FALSE(c.threshold(hal::Colour::green).enabled);
  EXPECT_FALSE(c.threshold(hal::Colour::orange).enabled);
}

TEST(CameraCalibration, DefaultsAreThePlatformGeometryAndAllSevenColours) {
  const CameraCalibration c = default_calibration();
  EXPECT_EQ(c.width_px, 352);
  EXPECT_EQ(c.height_px, 288);
  EXPECT_DOUBLE_EQ(c.centre_x_px, 182);
  EXPECT_DOUBLE_EQ(c.centre_y_px, 144);
  EXPECT_DOUBLE_EQ(c.radius_px, 140);
  EXPECT_DOUBLE_EQ(c.alpha_cm, 1.25455);
  EXPECT_DOUBLE_EQ(c.beta, 1.03848);
  EXPECT_DOUBLE_EQ(c.max_distance_cm, 33.5);
  for (const hal::Colour col : kDetectedColours) EXPECT_TRUE(c.threshold(col).enabled) << hal::colour_name(col);
  // Geometry only: the defaults' colours stay.
  const CameraCalibration g = parse_calibration("[mask]\nradius_px = 100\n", "g.toml");
  EXPECT_DOUBLE_EQ(g.radius_px, 100);
  EXPECT_TRUE(g.threshold(hal::Colour::magenta).enabled);
}

TEST(CameraCalibration, RoundTripsThroughTomlAndFile) {
  const CameraCalibration c = parse_calibration(kGood, "cam.toml");
  const CameraCalibration d = parse_calibration(to_toml(c), "again.toml");
  EXPECT_EQ(to_toml(c), to_toml(d));
  EXPECT_DOUBLE_EQ(d.threshold(hal::Colour::cyan).hue_max_deg, 190.5);
  testing::TempDir dir("calib");
  write_calibration(c, dir.file("c.toml"));
  const CameraCalibration e = load_calibration(dir.file("c.toml"));
  EXPECT_EQ(to_toml(e), to_toml(c));
}

TEST(CameraCalibration, ErrorsNameTheFileAndTheKey) {
  std::string msg;
  EXPECT_EQ(error_key("[mask]\nradius = 3\n", &msg), "mask.radius");
  EXPECT_NE(msg.find("unknown key"), std::string::npos) << msg;
  EXPECT_NE(msg.find("cam.toml"), std::string::npos) << msg;
  EXPECT_EQ(error_key("[lens]\n"), "lens");
  EXPECT_EQ(error_key("mask = 3\n"), "mask");
  EXPECT_EQ(error_key("[image]\nwidth = \"352\"\n", &msg), "image.width");
  EXPECT_NE(msg.find("expected an integer"), std::string::npos) << msg;
  EXPECT_EQ(error_key("[image]\nwidth = 351\n"), "image.width");  // YUYV needs an even width
  EXPECT_EQ(error_key("[mask]\ncentre_x_px = 400\n"), "mask.centre_x_px");
  EXPECT_EQ(error_key("[mask]\ninner_radius_px = 150\n"), "mask.inner_radius_px");
  EXPECT_EQ(error_key("[distance]\nbeta = 0.9\n"), "distance.beta");
  EXPECT_EQ(error_key("[distance]\nalpha_cm = -1\n"), "distance.alpha_cm");
  EXPECT_EQ(error_key("[distance]\nmax_distance_cm = 0\n"), "distance.max_distance_cm");

  const std::string colour_head = "[colours.red]\nhue_min_deg = 340\nhue_max_deg = 20\nsat_min = 0.4\nval_min = 0.3\n";
  EXPECT_EQ(error_key(colour_head + "area_min_px = 2\n", &msg), "colours.red.area_max_px");
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  EXPECT_EQ(error_key(colour_head + "area_min_px = 20\narea_max_px = 10\n"), "colours.red.area_max_px");
  EXPECT_EQ(error_key(colour_head + "area_min_px = 0\narea_max_px = 10\n"), "colours.red.area_min_px");
  EXPECT_EQ(error_key(colour_head + "area_min_px = 1\narea_max_px = 10\nsat_max = 0.2\n"), "colours.red.sat_max");
  EXPECT_EQ(error_key(colour_head + "area_min_px = 1\narea_max_px = 10\nhue = 3\n"), "colours.red.hue");
  EXPECT_EQ(error_key("[colours.red]\nhue_min_deg = 360\nhue_max_deg = 20\nsat_min = 0.4\nval_min = 0.3\n"
                      "area_min_px = 1\narea_max_px = 10\n"),
            "colours.red.hue_min_deg");
  EXPECT_EQ(error_key("[colours.purple]\n", &msg), "colours.purple");
  EXPECT_NE(msg.find("unknown colour"), std::string::npos) << msg;
  EXPECT_EQ(error_key("[colours.white]\n"), "colours.white");  // a hal colour, but not one TS-Swarm detects
  EXPECT_EQ(error_key("[colours]\n"), "colours");              // nothing left to detect
  EXPECT_EQ(error_key("[mask\nradius_px = 3\n", &msg), "");
  EXPECT_NE(msg.find("TOML syntax error"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 1"), std::string::npos) << msg;
}

TEST(CameraCalibration, MissingFileIsNamed) {
  try {
    load_calibration("/nonexistent/camera.toml");
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/camera.toml");
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tsswarm::runtime::camera
