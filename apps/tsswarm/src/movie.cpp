#include "tsswarm/app/movie.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

#include <opencv2/videoio.hpp>

#include "tsswarm/app/snapshot.hpp"

namespace tsswarm::app {

namespace {

void make_dir(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error("cannot create the directory " + dir.string() + (ec ? ": " + ec.message() : std::string()));
}

}  // namespace

struct MovieRecorder::Impl {
  cv::VideoWriter video;
};

void check_movie_options(const MovieOptions& o) {
  if (!o.movie.empty() && o.movie.extension() != ".avi")
    throw std::invalid_argument("--movie " + o.movie.string() + ": the movie must be an .avi file (MJPG)");
  if (!o.movie.empty() && std::filesystem::is_directory(o.movie))
    throw std::invalid_argument("--movie " + o.movie.string() + ": is a directory, not a file");
  if (o.every < 1) throw std::invalid_argument("--movie-every must be at least 1 step");
  if (!(o.fps > 0) || !std::isfinite(o.fps) || o.fps > 1000)
    throw std::invalid_argument("--movie-fps must be more than 0 and at most 1000");
  if (o.size_px < 64 || o.size_px > 4096) throw std::invalid_argument("--movie-size must be 64 to 4096 pixels");
}

MovieRecorder::MovieRecorder(const MovieOptions& o) : impl_(std::make_unique<Impl>()), o_(o) {
  check_movie_options(o_);
  if (!o_.movie.empty()) {
    make_dir(o_.movie.parent_path());
    // OpenCV's own MJPEG encoder: no codec library needed.
    impl_->video.open(o_.movie.string(), cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), o_.fps,
                      cv::Size(o_.size_px, o_.size_px), true);
    if (!impl_->video.isOpened()) throw std::runtime_error("cannot open the movie " + o_.movie.string() + " for writing");
  }
  if (!o_.frames.empty()) make_dir(o_.frames);
}

MovieRecorder::~MovieRecorder() {
  try {
    close();
  } catch (...) {  // a destructor must not throw
  }
}

void MovieRecorder::on_step(const sim::World& w) {
  if (w.steps_done() % o_.every != 0) return;
  const int margin = std::max(32, o_.size_px / 16);
  const cv::Mat img = render_snapshot(w, {.size_px = o_.size_px, .margin_px = margin, .title = o_.title});
  ++frames_;
  if (impl_->video.isOpened()) impl_->video.write(img);
  if (!o_.frames.empty()) {
    char name[48];
    std::snprintf(name, sizeof name, "frame-%06llu.png", static_cast<unsigned long long>(frames_));
    write_png(o_.frames / name, img);
  }
}

void MovieRecorder::close() {
  if (impl_ && impl_->video.isOpened()) impl_->video.release();
}

}  // namespace tsswarm::app
