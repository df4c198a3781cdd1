// hal::OmniCamera on the robot: a step's blobs come from that step's frame;
// a camera that disappears gives a degraded flag, a clear error and no blobs
// (never the last good ones), and recovers when it comes back.
#include <gtest/gtest.h>

#include <deque>
#include <filesystem>

#include "render.hpp"
#include "tsswarm/runtime/camera/board_camera.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"

namespace tsswarm::runtime::camera {
namespace {

// A source whose open/read results the test scripts.
class ScriptedSource final : public FrameSource {
 public:
  explicit ScriptedSource(Frame f) : frame_(std::move(f)) {}
  const std::string& name() const override { return name_; }
  bool open(std::string& error) override {
    ++opens;
    if (!plugged) {
      error = name_ + ": cannot open the camera device: No such file or directory";
      return false;
    }
    open_ = true;
    return true;
  }
  bool is_open() const override { return open_; }
  bool read(Frame& out, std::string& error) override {
    if (!plugged) {
      error = name_ + ": VIDIOC_DQBUF failed (camera gone?): No such device";
      return false;
    }
    out = frame_;
    return true;
  }
  void close() override { open_ = false; }

  bool plugged = true;
  int opens = 0;

 private:
  std::string name_ = "/dev/video1";
  Frame frame_;
  bool open_ = false;
};

Frame scene_frame(const CameraCalibration& cal, std::uint64_t seed) {
  hal::RandomStream rng(seed);
  Frame f = testing::floor_frame(cal, rng);
  const std::vector<hal::Blob> blobs = {{hal::Colour::cyan, 12.0, 0.3}, {hal::Colour::yellow, 25.0, -1.2}};
  testing::render_blobs(f, cal, blobs, rng);
  return f;
}

TEST(BoardCamera, PublishesTheBlobsOfEachStepsFrame) {
  const CameraCalibration cal = default_calibration();
  auto src = std::make_unique<ScriptedSource>(scene_frame(cal, 1));
  BoardCamera cam(std::move(src), cal);
  EXPECT_TRUE(cam.blobs().empty());  // before the first sense
  EXPECT_TRUE(cam.sense());
  EXPECT_FALSE(cam.degraded());
  ASSERT_EQ(cam.blobs().size(), 2u);
  EXPECT_EQ(cam.blobs()[0].colour, hal::Colour::cyan);  // raster order: the upper blob (row 87) first
  EXPECT_EQ(cam.frames(), 1u);
  EXPECT_TRUE(cam.last_error().empty());
}

TEST(BoardCamera, ADisappearingCameraIsDegradedWithoutStaleBlobsAndRecovers) {
  const CameraCalibration cal = default_calibration();
  auto owned = std::make_unique<ScriptedSource>(scene_frame(cal, 2));
  ScriptedSource& src = *owned;
  BoardCamera cam(std::move(owned), cal, BoardCameraOptions{3});
  ASSERT_TRUE(cam.sense());
  ASSERT_EQ(cam.blobs().size(), 2u);

  src.plugged = false;  // unplugged between two steps
  EXPECT_FALSE(cam.sense());
  EXPECT_TRUE(cam.degraded());
  EXPECT_TRUE(cam.blobs().empty());  // not the previous step's blobs
  EXPECT_NE(cam.last_error().find("camera degraded: /dev/video1: VIDIOC_DQBUF failed"), std::string::npos)
      << cam.last_error();
  EXPECT_FALSE(src.is_open());  // closed, to be re-opened
  const int opens = src.opens;
  // Re-open attempts every 3rd step; each fails while unplugged.
  for (int i = 0; i < 6; ++i) {
    EXPECT_FALSE(cam.sense());
    EXPECT_TRUE(cam.degraded());
    EXPECT_TRUE(cam.blobs().empty());
  }
  EXPECT_EQ(src.opens - opens, 2);
  EXPECT_NE(cam.last_error().find("cannot open the camera device"), std::string::npos) << cam.last_error();

  src.plugged = true;  // back
  int steps = 0;
  while (!cam.sense() && steps < 10) ++steps;
  EXPECT_LE(steps, 2);  // within the re-open interval
  EXPECT_FALSE(cam.degraded());
  EXPECT_EQ(cam.blobs().size(), 2u);
  EXPECT_EQ(cam.reopens(), 1u);
  EXPECT_EQ(cam.error_count(), 3u);  // the read failure and two failed opens
}

TEST(BoardCamera, AFileCameraWhoseFolderVanishesAndComesBack) {
  const CameraCalibration cal = default_calibration();
  testing::TempDir dir("vanish");
  const std::filesystem::path frames = dir.path / "frames";
  std::filesystem::create_directories(frames);
  write_ppm((frames / "0001.ppm").string(), scene_frame(cal, 3));
  write_ppm((frames / "0002.ppm").string(), scene_frame(cal, 4));
  BoardCamera cam(std::make_unique<FileFrameSource>(frames.string()), cal, BoardCameraOptions{1});
  ASSERT_TRUE(cam.sense()) << cam.last_error();
  EXPECT_EQ(cam.blobs().size(), 2u);

  std::filesystem::rename(frames, dir.path / "gone");
  EXPECT_FALSE(cam.sense());
  EXPECT_TRUE(cam.degraded());
  EXPECT_TRUE(cam.blobs().empty());
  EXPECT_NE(cam.last_error().find((frames / "0002.ppm").string() + ": cannot open the image file"), std::string::npos)
      << cam.last_error();
  EXPECT_FALSE(cam.sense());
  EXPECT_NE(cam.last_error().find(frames.string() + ": no such frame directory"), std::string::npos)
      << cam.last_error();

  std::filesystem::rename(dir.path / "gone", frames);
  EXPECT_TRUE(cam.sense()) << cam.last_error();
  EXPECT_FALSE(cam.degraded());
  EXPECT_EQ(cam.blobs().size(), 2u);
}

TEST(BoardCamera, AFrameOfTheWrongSizeDegradesTheCamera) {
  const CameraCalibration cal = default_calibration();
  Frame small;
  small.resize(160, 120);
  BoardCamera cam(std::make_unique<ScriptedSource>(small), cal);
  EXPECT_FALSE(cam.sense());
  EXPECT_TRUE(cam.degraded());
  EXPECT_NE(cam.last_error().find("/dev/video1: frame is 160x120"), std::string::npos) << cam.last_error();
}

TEST(BoardCamera, RejectsBadArguments) {
  const CameraCalibration cal = default_calibration();
  EXPECT_THROW(BoardCamera(nullptr, cal), std::invalid_argument);
  EXPECT_THROW(BoardCamera(std::make_unique<ScriptedSource>(Frame{}), cal, BoardCameraOptions{0}),
               std::invalid_argument);
  CameraCalibration bad = cal;
  bad.beta = 1.0;
  EXPECT_THROW(BoardCamera(std::make_unique<ScriptedSource>(Frame{}), bad), CalibrationError);
}

}  // namespace
}  // namespace tsswarm::runtime::camera
