// tsswarm-calibrate-camera on synthetic frames: a target of a known colour in
// a known circle gives thresholds that contain its hue and exclude the
// neighbouring colours; the file it writes loads and detects the target.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>

#include "render.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/calibrate.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"

namespace tsswarm::runtime::camera {
namespace {

// Frames with a target disc of hue `hue` (+- 4 degrees of per-pixel jitter)
// at (250, 100) and a cyan distractor outside the target circle.
void write_frames(const testing::TempDir& dir, double hue, int n) {
  const CameraCalibration cal = default_calibration();
  hal::RandomStream rng(11);
  for (int i = 0; i < n; ++i) {
    Frame f = testing::floor_frame(cal, rng);
    for (int row = 96; row <= 104; ++row)
      for (int col = 246; col <= 254; ++col) {
        if ((col - 250) * (col - 250) + (row - 100) * (row - 100) > 9) continue;
        const testing::Rgb c = testing::hsv_to_rgb(hue + rng.uniform(-4, 4), rng.uniform(0.8, 1.0), rng.uniform(0.75, 0.95));
        std::uint8_t* p = f.pixel(col, row);
        p[0] = static_cast<std::uint8_t>(c.r), p[1] = static_cast<std::uint8_t>(c.g), p[2] = static_cast<std::uint8_t>(c.b);
      }
    testing::paint_disc(f, 262, 100, 2.0, testing::led_rgb(hal::Colour::cyan));
    char name[32];
    std::snprintf(name, sizeof name, "f%03d.ppm", 100 + i);
    write_ppm(dir.file(name), f);
  }
}

int run(const std::vector<std::string>& args, std::string& out, std::string& err) {
  std::ostringstream o, e;
  const int rc = calibrate_camera_main(args, o, e);
  out = o.str();
  err = e.str();
  return rc;
}

TEST(CalibrateCamera, DerivesOrangeThresholdsFromFramesAndWritesTheFile) {
  testing::TempDir dir("calorange");
  write_frames(dir, 30.0, 5);
  const std::string outfile = dir.file("camera.toml");
  std::string out, err;
  ASSERT_EQ(run({"--colour", "orange", "--target", "250,100,6", "--frames", dir.path.string(), "--out", outfile}, out,
                err),
            0)
      << err;
  for (const char* step : {"step 1/5", "step 2/5", "step 3/5", "step 4/5", "step 5/5"})
    EXPECT_NE(out.find(step), std::string::npos) << out;
  EXPECT_NE(out.find("detected in 5 of 5 frames"), std::string::npos) << out;
  const CameraCalibration cal = load_calibration(outfile);
  const ColourThreshold& t = cal.threshold(hal::Colour::orange);
  EXPECT_TRUE(hue_in_range(26, t.hue_min_deg, t.hue_max_deg));
  EXPECT_TRUE(hue_in_range(34, t.hue_min_deg, t.hue_max_deg));
  EXPECT_FALSE(hue_in_range(15, t.hue_min_deg, t.hue_max_deg));  // red side
  EXPECT_FALSE(hue_in_range(48, t.hue_min_deg, t.hue_max_deg));  // yellow side
  EXPECT_GE(t.sat_min, 0.5);
  EXPECT_LE(t.sat_min, 0.8);
  EXPECT_GE(t.val_min, 0.5);
  EXPECT_LE(t.val_min, 0.75);
  // The other colours are the defaults, untouched.
  EXPECT_EQ(cal.threshold(hal::Colour::cyan).hue_min_deg, default_calibration().threshold(hal::Colour::cyan).hue_min_deg);
}

TEST(CalibrateCamera, ARedTargetGivesAWrappingHueRangeOverABaseFile) {
  testing::TempDir dir("calred");
  write_frames(dir, 0.0, 3);
  CameraCalibration base = default_calibration();
  base.threshold(hal::Colour::red).area_max_px = 77;
  write_calibration(base, dir.file("base.toml"));
  std::string out, err;
  const std::string base_file = dir.file("base.toml"), red_file = dir.file("red.toml"), frames = dir.path.string();
  const std::vector<std::string> args = {"--colour", "red",     "--target", "250,100,5", "--frames", frames,
                                         "--count",  "3",       "--base",   base_file,   "--out",    red_file};
  ASSERT_EQ(run(args, out, err), 0) << err;
  EXPECT_NE(out.find("wraps through 0"), std::string::npos) << out;
  const ColourThreshold t = load_calibration(red_file).threshold(hal::Colour::red);
  EXPECT_GT(t.hue_min_deg, t.hue_max_deg);
  EXPECT_TRUE(hue_in_range(357, t.hue_min_deg, t.hue_max_deg));
  EXPECT_TRUE(hue_in_range(3, t.hue_min_deg, t.hue_max_deg));
  EXPECT_FALSE(hue_in_range(20, t.hue_min_deg, t.hue_max_deg));
  EXPECT_EQ(t.area_max_px, 77);  // kept from the base
}

TEST(CalibrateCamera, AnEmptyTargetOrBadArgumentsFailClearly) {
  testing::TempDir dir("calbad");
  write_frames(dir, 120.0, 2);
  std::string out, err;
  EXPECT_EQ(run({"--colour", "green", "--target", "100,200,5", "--frames", dir.path.string(), "--out",
                 dir.file("g.toml")},
                out, err),
            1);
  EXPECT_NE(err.find("lit, saturated pixels in the target"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("g.toml")));
  EXPECT_EQ(run({"--colour", "purple", "--target", "1,2,3", "--frames", "x", "--out", "y"}, out, err), 2);
  EXPECT_NE(err.find("--colour"), std::string::npos) << err;
  EXPECT_EQ(run({"--colour", "red", "--target", "1,2", "--frames", "x", "--out", "y"}, out, err), 2);
  EXPECT_NE(err.find("--target: expected COL,ROW,RADIUS_PX"), std::string::npos) << err;
  EXPECT_EQ(run({"--colour", "red", "--target", "1,2,3", "--out", "y"}, out, err), 2);
  EXPECT_NE(err.find("exactly one of --frames and --device"), std::string::npos) << err;
  const std::string none = dir.file("none");
  const std::vector<std::string> missing = {"--colour", "red", "--target", "1,2,3", "--frames", none, "--out", "y"};
  EXPECT_EQ(run(missing, out, err), 1);
  const std::string want = none + ": no such frame directory";
  EXPECT_NE(err.find(want), std::string::npos) << err;
  EXPECT_EQ(run({"--help"}, out, err), 0);
  EXPECT_NE(out.find("usage: tsswarm-calibrate-camera"), std::string::npos);
}

}  // namespace
}  // namespace tsswarm::runtime::camera
