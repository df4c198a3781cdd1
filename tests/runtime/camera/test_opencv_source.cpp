// OpenCvFrameSource (host builds with OpenCV videoio): frames rendered with
// render.hpp are written as a PNG sequence (lossless) and as an MJPG .avi,
// read back through OpenCvFrameSource + BoardCamera, and the detected blobs
// are compared with the rendered ones within the scene tests' tolerances
// (test_sim_scenes.cpp): every blob matched one-to-one by a blob of its
// colour within 0.02 rad and 2 % + 0.2 cm, nothing else detected. Errors: a
// missing device or file degrades the camera with a message naming the
// source; a frame of the wrong size is refused, naming both sizes.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "render.hpp"
#include "tsswarm/runtime/camera/board_camera.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/opencv_source.hpp"

namespace tsswarm::runtime::camera {
namespace {

constexpr double kAngleTolRad = 0.02;
constexpr double kDistTolFrac = 0.02;
constexpr double kDistTolCm = 0.2;

static_assert(TSSWARM_CAMERA_HAVE_OPENCV == 1);

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2 * testing::kPi);
  if (d > testing::kPi) d -= 2 * testing::kPi;
  if (d < -testing::kPi) d += 2 * testing::kPi;
  return std::abs(d);
}

// Scene k: seven LEDs, one of each colour, well apart (>= 7 px) and in range,
// turned by 0.4 rad per frame so that every frame differs.
std::vector<hal::Blob> scene(int k) {
  std::vector<hal::Blob> b = {{hal::Colour::red, 12.0, 0.3},     {hal::Colour::green, 18.0, -1.2},
                              {hal::Colour::blue, 25.0, 2.0},    {hal::Colour::orange, 15.0, -2.6},
                              {hal::Colour::cyan, 22.0, 1.1},    {hal::Colour::yellow, 28.0, -0.4},
                              {hal::Colour::magenta, 10.0, 3.0}};
  for (hal::Blob& x : b) {
    x.angle_rad += 0.4 * k;
    while (x.angle_rad > testing::kPi) x.angle_rad -= 2 * testing::kPi;
  }
  return b;
}

Frame render(const CameraCalibration& cal, int k) {
  hal::RandomStream rng(static_cast<std::uint64_t>(100 + k));
  Frame f = testing::floor_frame(cal, rng);
  const std::vector<hal::Blob> b = scene(k);
  testing::render_blobs(f, cal, b, rng);
  return f;
}

cv::Mat to_bgr(const Frame& f) {
  const cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Writes frames 0..n-1 as dir/0000.png ...; returns the sequence pattern.
std::string write_png_sequence(const testing::TempDir& dir, const CameraCalibration& cal, int n) {
  for (int k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.png", k);
    EXPECT_TRUE(cv::imwrite(dir.file(name), to_bgr(render(cal, k))));
  }
  return dir.file("%04d.png");
}

struct Worst {
  double angle = 0, dist_frac = 0;
};

// One-to-one match of `truth` by `got` (greedy, nearest in angle).
void expect_match(const std::vector<hal::Blob>& truth, std::span<const hal::Blob> got, const std::string& what,
                  Worst& w) {
  ASSERT_EQ(got.size(), truth.size()) << what;
  std::vector<bool> used(got.size(), false);
  for (const hal::Blob& t : truth) {
    int best = -1;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (used[i] || got[i].colour != t.colour) continue;
      if (best < 0 || angle_diff(got[i].angle_rad, t.angle_rad) <
                          angle_diff(got[static_cast<std::size_t>(best)].angle_rad, t.angle_rad))
        best = static_cast<int>(i);
    }
    ASSERT_GE(best, 0) << what << ": no " << hal::colour_name(t.colour) << " blob";
    used[static_cast<std::size_t>(best)] = true;
    const hal::Blob& g = got[static_cast<std::size_t>(best)];
    const double da = angle_diff(g.angle_rad, t.angle_rad), dd = std::abs(g.distance_cm - t.distance_cm);
    EXPECT_LE(da, kAngleTolRad) << what << " " << hal::colour_name(t.colour);
    EXPECT_LE(dd, kDistTolFrac * t.distance_cm + kDistTolCm) << what << " " << hal::colour_name(t.colour);
    w.angle = std::max(w.angle, da);
    w.dist_frac = std::max(w.dist_frac, dd / t.distance_cm);
  }
}

TEST(OpenCvFrameSource, PngSequenceThroughBoardCameraMatchesTheRenderedScenes) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("ocv-png");
  const std::string pattern = write_png_sequence(dir, cal, 3);
  BoardCamera camera(std::make_unique<OpenCvFrameSource>(pattern, OpenCvOptions{cal.width_px, cal.height_px}), cal);
  Worst w;
  for (int step = 0; step < 5; ++step) {  // 3 frames, then the loop starts again
    ASSERT_TRUE(camera.sense()) << camera.last_error();
    expect_match(scene(step % 3), camera.blobs(), "PNG frame " + std::to_string(step % 3), w);
  }
  EXPECT_FALSE(camera.degraded());
  EXPECT_EQ(camera.frames(), 5u);
  std::printf("[ opencv ] PNG: worst angle error %.4f rad, worst distance error %.2f %%\n", w.angle,
              100.0 * w.dist_frac);
}

TEST(OpenCvFrameSource, MjpgAviThroughBoardCameraMatchesTheRenderedScenes) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("ocv-avi");
  const std::string avi = dir.file("frames.avi");
  {
    cv::VideoWriter writer(avi, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                           cv::Size(cal.width_px, cal.height_px), true);
    ASSERT_TRUE(writer.isOpened()) << "no MJPG writer in this OpenCV";
    writer.set(cv::VIDEOWRITER_PROP_QUALITY, 95);
    for (int k = 0; k < 3; ++k) writer.write(to_bgr(render(cal, k)));
  }
  BoardCamera camera(std::make_unique<OpenCvFrameSource>(avi, OpenCvOptions{cal.width_px, cal.height_px}), cal);
  Worst w;
  for (int step = 0; step < 4; ++step) {
    ASSERT_TRUE(camera.sense()) << camera.last_error();
    expect_match(scene(step % 3), camera.blobs(), "MJPG frame " + std::to_string(step % 3), w);
  }
  std::printf("[ opencv ] MJPG: worst angle error %.4f rad, worst distance error %.2f %%\n", w.angle,
              100.0 * w.dist_frac);
}

TEST(OpenCvFrameSource, WithoutLoopTheEndOfTheSequenceIsAnError) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("ocv-end");
  const std::string pattern = write_png_sequence(dir, cal, 2);
  OpenCvFrameSource src(pattern, OpenCvOptions{cal.width_px, cal.height_px, /*loop=*/false});
  EXPECT_FALSE(src.is_device());
  std::string err;
  ASSERT_TRUE(src.open(err)) << err;
  Frame f;
  ASSERT_TRUE(src.read(f, err)) << err;
  EXPECT_EQ(f.format, PixelFormat::rgb24);
  EXPECT_EQ(f.width, cal.width_px);
  EXPECT_EQ(f.height, cal.height_px);
  // BGR -> RGB: the pixels are exactly the rendered frame's.
  EXPECT_EQ(f.data, render(cal, 0).data);
  ASSERT_TRUE(src.read(f, err)) << err;
  EXPECT_FALSE(src.read(f, err));
  EXPECT_NE(err.find(pattern), std::string::npos) << err;
  EXPECT_NE(err.find("end of frames"), std::string::npos) << err;
  EXPECT_FALSE(src.is_open());
}

TEST(OpenCvFrameSource, AMissingDeviceDegradesTheCameraNamingTheDevice) {
  const CameraCalibration cal = default_calibration();
  const std::string dev = "/dev/tsswarm-no-such-video";
  auto src = std::make_unique<OpenCvFrameSource>(dev, OpenCvOptions{cal.width_px, cal.height_px});
  EXPECT_TRUE(src->is_device());
  BoardCamera camera(std::move(src), cal, BoardCameraOptions{1});
  EXPECT_FALSE(camera.sense());
  EXPECT_TRUE(camera.degraded());
  EXPECT_TRUE(camera.blobs().empty());
  EXPECT_NE(camera.last_error().find("camera degraded: " + dev + ": cannot open"), std::string::npos)
      << camera.last_error();
  EXPECT_FALSE(camera.sense());  // re-opened every step (interval 1), still gone
  EXPECT_EQ(camera.error_count(), 2u);
}

TEST(OpenCvFrameSource, AMissingFileDegradesTheCameraAndItRecoversWhenTheFramesAppear) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("ocv-missing");
  const std::string pattern = dir.file("%04d.png");
  BoardCamera camera(std::make_unique<OpenCvFrameSource>(pattern, OpenCvOptions{cal.width_px, cal.height_px}), cal,
                     BoardCameraOptions{1});
  EXPECT_FALSE(camera.sense());
  EXPECT_TRUE(camera.degraded());
  EXPECT_TRUE(camera.blobs().empty());
  EXPECT_NE(camera.last_error().find(pattern), std::string::npos) << camera.last_error();
  EXPECT_NE(camera.last_error().find("cannot open the video file or image sequence"), std::string::npos)
      << camera.last_error();
  write_png_sequence(dir, cal, 1);
  ASSERT_TRUE(camera.sense()) << camera.last_error();
  EXPECT_FALSE(camera.degraded());
  EXPECT_EQ(camera.reopens(), 1u);
  Worst w;
  expect_match(scene(0), camera.blobs(), "after recovery", w);
}

TEST(OpenCvFrameSource, AFrameOfTheWrongSizeIsRefusedNamingTheSourceAndBothSizes) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("ocv-size");
  cv::Mat small(240, 320, CV_8UC3, cv::Scalar(40, 40, 40));
  ASSERT_TRUE(cv::imwrite(dir.file("0000.png"), small));
  const std::string pattern = dir.file("%04d.png");
  BoardCamera camera(std::make_unique<OpenCvFrameSource>(pattern, OpenCvOptions{cal.width_px, cal.height_px}), cal);
  EXPECT_FALSE(camera.sense());
  EXPECT_TRUE(camera.degraded());
  EXPECT_TRUE(camera.blobs().empty());
  const std::string& e = camera.last_error();
  EXPECT_NE(e.find(pattern + ": frame is 320x240, not the configured 352x288"), std::string::npos) << e;
  EXPECT_NE(e.find("does not resize"), std::string::npos) << e;
  EXPECT_FALSE(camera.source().is_open());
}

TEST(OpenCvFrameSource, RejectsBadOptions) {
  EXPECT_THROW(OpenCvFrameSource("x.avi", OpenCvOptions{0, 288}), std::invalid_argument);
  EXPECT_THROW(OpenCvFrameSource("x.avi", OpenCvOptions{352, -1}), std::invalid_argument);
  EXPECT_THROW(OpenCvFrameSource("/dev/video0", OpenCvOptions{352, 288, true, 0}), std::invalid_argument);
  // Construction opens nothing.
  OpenCvFrameSource src("/dev/video0");
  EXPECT_FALSE(src.is_open());
  std::string err;
  Frame f;
  EXPECT_FALSE(src.read(f, err));
  EXPECT_EQ(err, "/dev/video0: frame source is not open");
}

}  // namespace
}  // namespace tsswarm::runtime::camera
