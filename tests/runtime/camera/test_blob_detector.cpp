// The blob detector on hand-drawn frames: angle and distance conventions, hue
// wrap-around, area limits, the mask ring, 4-connectivity, the distance cut.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "render.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/hsv.hpp"

namespace tsswarm::runtime::camera {
namespace {

using testing::kPi;
using testing::paint_disc;

Frame dark(const CameraCalibration& cal) {
  Frame f;
  f.resize(cal.width_px, cal.height_px);
  for (auto& b : f.data) b = 30;
  return f;
}

testing::Rgb rgb_of(hal::Colour c) { return testing::led_rgb(c); }

TEST(CameraHsv, LedColoursHaveTheirNominalHues) {
  EXPECT_DOUBLE_EQ(rgb_to_hsv(255, 0, 0).hue_deg, 0);
  EXPECT_DOUBLE_EQ(rgb_to_hsv(0, 255, 0).hue_deg, 120);
  EXPECT_DOUBLE_EQ(rgb_to_hsv(0, 0, 255).hue_deg, 240);
  EXPECT_DOUBLE_EQ(rgb_to_hsv(0, 255, 255).hue_deg, 180);
  EXPECT_DOUBLE_EQ(rgb_to_hsv(255, 255, 0).hue_deg, 60);
  EXPECT_DOUBLE_EQ(rgb_to_hsv(255, 0, 255).hue_deg, 300);
  EXPECT_NEAR(rgb_to_hsv(255, 128, 0).hue_deg, 30.118, 0.001);
  EXPECT_NEAR(rgb_to_hsv(255, 0, 20).hue_deg, 355.3, 0.01);
  const Hsv g = rgb_to_hsv(100, 100, 100);
  EXPECT_EQ(g.sat, 0.0);
  EXPECT_NEAR(g.val, 100.0 / 255.0, 1e-12);
  EXPECT_TRUE(hue_in_range(350, 340, 20));
  EXPECT_TRUE(hue_in_range(5, 340, 20));
  EXPECT_FALSE(hue_in_range(30, 340, 20));
  EXPECT_FALSE(hue_in_range(330, 340, 20));
  EXPECT_TRUE(hue_in_range(30, 20, 42));
  EXPECT_FALSE(hue_in_range(50, 20, 42));
}

TEST(BlobDetector, AngleConventionIsCcwWithFrontUp) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  struct Case {
    double dcol, drow, angle;
  };
  // Up = front (0), left = +pi/2 (CCW), right = -pi/2, down = pi (not -pi).
  for (const Case c : {Case{0, -60, 0.0}, Case{-60, 0, kPi / 2}, Case{60, 0, -kPi / 2}, Case{0, 60, kPi},
                       Case{-42, -42, kPi / 4}, Case{30, 40, -kPi / 2 - std::atan2(40.0, 30.0)}}) {
    const double r = std::hypot(c.dcol, c.drow);  // px
    Frame f = dark(cal);
    paint_disc(f, cal.centre_x_px + c.dcol, cal.centre_y_px + c.drow, 2.0, rgb_of(hal::Colour::cyan));
    std::vector<hal::Blob> blobs;
    det.detect(f, blobs);
    ASSERT_EQ(blobs.size(), 1u) << c.dcol << "," << c.drow;
    EXPECT_EQ(blobs[0].colour, hal::Colour::cyan);
    EXPECT_NEAR(blobs[0].angle_rad, c.angle, 1e-9) << c.dcol << "," << c.drow;
    EXPECT_GT(blobs[0].angle_rad, -kPi);
    EXPECT_LE(blobs[0].angle_rad, kPi);
    EXPECT_NEAR(blobs[0].distance_cm, cal.alpha_cm * std::pow(cal.beta, r), 1e-9);
  }
}

TEST(BlobDetector, RedHueWrapsThroughZero) {
  const CameraCalibration cal = default_calibration();  // red: 345..15
  BlobDetector det(cal);
  Frame f = dark(cal);
  paint_disc(f, 182, 84, 2.0, testing::hsv_to_rgb(352, 1, 0.9));  // just below 360
  paint_disc(f, 242, 144, 2.0, testing::hsv_to_rgb(8, 1, 0.9));   // just above 0
  paint_disc(f, 122, 144, 2.0, testing::hsv_to_rgb(330, 1, 0.9)); // outside both ends: nothing
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_EQ(blobs[0].colour, hal::Colour::red);
  EXPECT_EQ(blobs[1].colour, hal::Colour::red);
  EXPECT_NEAR(blobs[0].angle_rad, 0.0, 1e-9);
  EXPECT_NEAR(blobs[1].angle_rad, -kPi / 2, 1e-9);
}

TEST(BlobDetector, EachTaskAndRoleColourIsClassified) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  for (const hal::Colour c : kDetectedColours) {
    Frame f = dark(cal);
    paint_disc(f, 182, 94, 2.0, rgb_of(c));
    std::vector<hal::Blob> blobs;
    det.detect(f, blobs);
    ASSERT_EQ(blobs.size(), 1u) << hal::colour_name(c);
    EXPECT_EQ(blobs[0].colour, c) << hal::colour_name(c);
  }
  // Grey, dim and white pixels are nothing.
  Frame f = dark(cal);
  paint_disc(f, 182, 94, 3.0, {200, 200, 200});
  paint_disc(f, 182, 194, 3.0, {60, 0, 0});  // saturated but too dark
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  EXPECT_TRUE(blobs.empty());
}

TEST(BlobDetector, AreaLimitsDropTooSmallAndTooLargeComponents) {
  CameraCalibration cal = default_calibration();
  cal.threshold(hal::Colour::yellow).area_min_px = 10;
  cal.threshold(hal::Colour::yellow).area_max_px = 40;
  BlobDetector det(cal);
  Frame f = dark(cal);
  paint_disc(f, 182, 74, 1.0, rgb_of(hal::Colour::yellow));   // 5 px: too small
  paint_disc(f, 252, 144, 2.0, rgb_of(hal::Colour::yellow));  // 13 px: kept
  paint_disc(f, 112, 144, 5.0, rgb_of(hal::Colour::yellow));  // 81 px: too large
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].angle_rad, -kPi / 2, 1e-9);
  ASSERT_EQ(det.components().size(), 1u);
  EXPECT_EQ(det.components()[0].area_px, 13);
}

TEST(BlobDetector, PixelsOutsideTheMaskRingAreIgnored) {
  CameraCalibration cal = default_calibration();
  cal.inner_radius_px = 20;
  BlobDetector det(cal);
  Frame f = dark(cal);
  paint_disc(f, 10, 10, 3.0, rgb_of(hal::Colour::magenta));    // image corner, outside the mirror
  paint_disc(f, 182 + 145, 144, 3.0, rgb_of(hal::Colour::magenta));  // just outside radius 140
  paint_disc(f, 182 + 5, 144, 3.0, rgb_of(hal::Colour::magenta));    // inside the inner circle
  paint_disc(f, 182, 144 - 80, 2.0, rgb_of(hal::Colour::magenta));  // in the ring: seen
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_NEAR(blobs[0].angle_rad, 0.0, 1e-9);
  // A disc straddling the outer circle: only its inside part counts.
  Frame g = dark(cal);
  for (int col = 182 + 138; col <= 182 + 142; ++col) {
    std::uint8_t* p = g.pixel(col, 144);
    p[0] = 255, p[1] = 0, p[2] = 255;
  }
  CameraCalibration one = cal;
  one.threshold(hal::Colour::magenta).area_min_px = 1;
  BlobDetector det1(one);
  det1.detect(g, blobs);
  ASSERT_EQ(det1.components().size(), 1u);
  EXPECT_EQ(det1.components()[0].area_px, 3);  // columns 320, 321, 322 are within 140 px
}

TEST(BlobDetector, ComponentsAreFourConnectedAndPerColour) {
  CameraCalibration cal = default_calibration();
  for (const hal::Colour c : kDetectedColours) cal.threshold(c).area_min_px = 1;
  cal.max_distance_cm = 1e9;
  BlobDetector det(cal);
  Frame f = dark(cal);
  auto put = [&](int col, int row, hal::Colour c) {
    const testing::Rgb v = rgb_of(c);
    std::uint8_t* p = f.pixel(col, row);
    p[0] = static_cast<std::uint8_t>(v.r), p[1] = static_cast<std::uint8_t>(v.g), p[2] = static_cast<std::uint8_t>(v.b);
  };
  // Diagonal neighbours: two components.
  put(150, 100, hal::Colour::green);
  put(151, 101, hal::Colour::green);
  // A U shape joined only at the bottom row: one component of 7 pixels.
  for (int row = 120; row <= 122; ++row) put(200, row, hal::Colour::blue), put(202, row, hal::Colour::blue);
  put(201, 122, hal::Colour::blue);
  // Touching pixels of different colours: two components.
  put(160, 180, hal::Colour::cyan);
  put(161, 180, hal::Colour::yellow);
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  ASSERT_EQ(det.components().size(), 5u);
  int blue = 0;
  for (const Component& c : det.components()) {
    if (c.colour == hal::Colour::blue) {
      ++blue;
      EXPECT_EQ(c.area_px, 7);
      EXPECT_NEAR(c.col, 201.0, 1e-12);
      EXPECT_NEAR(c.row, (120 + 121 + 122) * 2.0 / 7 + 122.0 / 7, 1e-12);
    } else {
      EXPECT_EQ(c.area_px, 1);
    }
  }
  EXPECT_EQ(blue, 1);
  EXPECT_EQ(blobs.size(), 5u);
}

TEST(BlobDetector, BlobsBeyondTheMaxDistanceAreDropped) {
  const CameraCalibration cal = default_calibration();  // 33.5 cm
  BlobDetector det(cal);
  Frame f = dark(cal);
  const auto near = testing::blob_pixel(cal, 30.0, 1.0);
  const auto far = testing::blob_pixel(cal, 40.0, -1.0);
  paint_disc(f, near.col, near.row, 2.0, rgb_of(hal::Colour::orange));
  paint_disc(f, far.col, far.row, 2.0, rgb_of(hal::Colour::orange));
  std::vector<hal::Blob> blobs;
  det.detect(f, blobs);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].colour, hal::Colour::orange);
  EXPECT_NEAR(blobs[0].distance_cm, 30.0, 0.5);
  EXPECT_NEAR(blobs[0].angle_rad, 1.0, 0.03);
  EXPECT_EQ(det.components().size(), 2u);  // both found, the far one cut by distance
}

TEST(BlobDetector, RejectsAFrameOfTheWrongSize) {
  BlobDetector det(default_calibration());
  Frame f;
  f.resize(320, 240);
  std::vector<hal::Blob> blobs;
  try {
    det.detect(f, blobs);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("320x240"), std::string::npos) << e.what();
  }
}

TEST(BlobDetector, RejectsAnInvalidCalibration) {
  CameraCalibration cal = default_calibration();
  cal.radius_px = -1;
  try {
    BlobDetector det(cal);
    FAIL() << "no error";
  } catch (const CalibrationError& e) {
    EXPECT_EQ(e.key(), "mask.radius_px");
  }
}

}  // namespace
}  // namespace tsswarm::runtime::camera
