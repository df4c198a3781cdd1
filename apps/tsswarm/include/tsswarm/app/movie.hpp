#pragma once
// An overhead movie of a run: one frame (render_snapshot, caption with the
// simulated time) every N steps, into an MJPG .avi (cv::VideoWriter) or a
// folder of numbered PNGs. Fed from RunOptions::on_step.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "tsswarm/sim/world.hpp"

namespace tsswarm::app {

struct MovieOptions {
  std::filesystem::path movie;   // .avi (MJPG); empty = none
  std::filesystem::path frames;  // folder for frame-000001.png, ...; empty = none
  std::uint64_t every = 10;      // a frame after every `every` steps (10 = one per simulated second)
  double fps = 10;               // playback rate of the .avi
  int size_px = 720;             // frames are size_px x size_px
  std::string title;             // caption prefix (the experiment's name)
};

// Checks the options (std::invalid_argument with a message naming the
// option: --movie must end in .avi, --movie-every >= 1, ...).
void check_movie_options(const MovieOptions& o);

class MovieRecorder {
 public:
  // Opens the outputs (creates their folders). Throws std::runtime_error if
  // the video cannot be opened or the folder created.
  explicit MovieRecorder(const MovieOptions& o);
  ~MovieRecorder();
  MovieRecorder(const MovieRecorder&) = delete;
  MovieRecorder& operator=(const MovieRecorder&) = delete;

  // After each step: adds a frame when w.steps_done() is a multiple of `every`.
  void on_step(const sim::World& w);
  // Flushes and closes the video. Called by the destructor too.
  void close();
  std::uint64_t frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  MovieOptions o_;
  std::uint64_t frames_ = 0;
};

}  // namespace tsswarm::app
