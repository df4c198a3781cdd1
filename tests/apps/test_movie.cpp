// The overhead movie: one frame every N steps, read back with
// cv::VideoCapture; the PNG frame sequence; option checks.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/movie.hpp"
#include "tsswarm/app/runner.hpp"

namespace tsswarm::app {
namespace {

namespace fs = std::filesystem;

class Movie : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tsswarm-movie-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `steps` steps of a small swarm with a recorder attached.
  std::uint64_t record(const MovieOptions& mo, double duration_s) const {
    Experiment e = parse_experiment_text("name = \"film\"\nduration_s = " + std::to_string(duration_s) +
                                             "\n[swarm]\nrobots = 4\nseed = 2\n[controller]\nled = \"cyan\"\n",
                                         "film.toml");
    e.output.quiet = true;
    MovieRecorder rec(mo);
    std::ostringstream sink;
    run_experiment(e, sink, false, {.write_outputs = false, .on_step = [&](const sim::World& w) { rec.on_step(w); }});
    rec.close();
    return rec.frames();
  }

  static int frames_in(const fs::path& avi, cv::Size* size = nullptr, double* fps = nullptr) {
    cv::VideoCapture cap(avi.string());
    if (!cap.isOpened()) return -1;
    if (fps) *fps = cap.get(cv::CAP_PROP_FPS);
    int n = 0;
    cv::Mat frame;
    while (cap.read(frame)) {
      if (size) *size = frame.size();
      ++n;
    }
    return n;
  }

  fs::path dir_;
};

TEST_F(Movie, OneFramePerNSteps) {
  MovieOptions mo;
  mo.movie = dir_ / "sub" / "film.avi";
  mo.every = 10;
  mo.size_px = 320;
  // 6 s = 60 steps -> 6 frames.
  EXPECT_EQ(record(mo, 6.0), 6u);
  ASSERT_TRUE(fs::exists(mo.movie));
  cv::Size size;
  double fps = 0;
  EXPECT_EQ(frames_in(mo.movie, &size, &fps), 6);
  EXPECT_EQ(size, cv::Size(320, 320));
  EXPECT_DOUBLE_EQ(fps, 10.0);

  // 45 steps, a frame every 7: 6 frames (steps 7, 14, ..., 42).
  mo.movie = dir_ / "film7.avi";
  mo.every = 7;
  mo.fps = 25;
  EXPECT_EQ(record(mo, 4.5), 6u);
  EXPECT_EQ(frames_in(mo.movie, nullptr, &fps), 6);
  EXPECT_DOUBLE_EQ(fps, 25.0);
}

TEST_F(Movie, FramesAsPngs) {
  MovieOptions mo;
  mo.frames = dir_ / "frames";
  mo.every = 5;
  mo.size_px = 480;
  EXPECT_EQ(record(mo, 2.0), 4u);  // 20 steps
  for (int i = 1; i <= 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06d.png", i);
    const cv::Mat img = cv::imread((mo.frames / name).string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_EQ(img.size(), cv::Size(480, 480));
  }
  EXPECT_FALSE(fs::exists(mo.frames / "frame-000005.png"));
  // The robots are drawn in their LED colour: 4 discs of ~8 px radius, many
  // pure cyan pixels.
  const cv::Mat img = cv::imread((mo.frames / "frame-000004.png").string(), cv::IMREAD_COLOR);
  int cyan = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) cyan += img.at<cv::Vec3b>(y, x) == cv::Vec3b(255, 255, 0);
  EXPECT_GT(cyan, 4 * 40);
}

TEST_F(Movie, FramesDiffer) {
  MovieOptions mo;
  mo.frames = dir_ / "f";
  mo.every = 20;
  mo.size_px = 200;
  ASSERT_EQ(record(mo, 4.0), 2u);
  const cv::Mat a = cv::imread((mo.frames / "frame-000001.png").string());
  const cv::Mat b = cv::imread((mo.frames / "frame-000002.png").string());
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  // The robots moved and the caption's time changed.
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0.0);
}

TEST_F(Movie, OptionChecks) {
  MovieOptions mo;
  mo.movie = "x.mp4";
  EXPECT_THROW(check_movie_options(mo), std::invalid_argument);
  mo.movie = "x.avi";
  mo.every = 0;
  EXPECT_THROW(check_movie_options(mo), std::invalid_argument);
  mo.every = 1;
  mo.fps = 0;
  EXPECT_THROW(check_movie_options(mo), std::invalid_argument);
  mo.fps = 10;
  mo.size_px = 10;
  EXPECT_THROW(check_movie_options(mo), std::invalid_argument);
  mo.size_px = 320;
  EXPECT_NO_THROW(check_movie_options(mo));
}

}  // namespace
}  // namespace tsswarm::app
