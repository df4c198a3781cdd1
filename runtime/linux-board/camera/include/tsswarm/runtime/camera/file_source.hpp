#pragma once
// A camera fed from image files (tests, the end-to-end test, replaying frames
// captured on a robot). Files are binary PPM ("P6", maxval 255, 8-bit RGB),
// read by this code (no imgcodecs needed on the robot).
//
// The path is either
//   - a directory: every regular file in it whose name ends in ".ppm", in
//     byte-wise name order;
//   - a list file (any other regular file that is not a .ppm): one image path
//     per line, relative to the list file's folder unless absolute; empty lines
//     and lines starting with '#' are skipped;
//   - a single .ppm file.
// open() lists the files (fails if there are none); each read() loads the
// next file from disk (so deleting the folder makes the camera disappear) and,
// with `loop`, starts again after the last; without it, read() fails at the
// end ("end of frames").
#include <cstdint>
#include <string>
#include <vector>

#include "tsswarm/runtime/camera/frame_source.hpp"

namespace tsswarm::runtime::camera {

class FileFrameSource final : public FrameSource {
 public:
  explicit FileFrameSource(std::string path, bool loop = true);

  const std::string& name() const override { return path_; }
  bool open(std::string& error) override;
  bool is_open() const override { return open_; }
  bool read(Frame& out, std::string& error) override;
  void close() override { open_ = false; }

  const std::vector<std::string>& files() const { return files_; }
  std::uint64_t frames_read() const { return frames_read_; }

 private:
  std::string path_;
  bool loop_;
  bool open_ = false;
  std::vector<std::string> files_;
  std::size_t next_ = 0;
  std::uint64_t frames_read_ = 0;
};

// Binary PPM I/O. read_ppm: false + `error` naming the file and the problem
// (not P6, maxval != 255, truncated, ...).
bool read_ppm(const std::string& path, Frame& out, std::string& error);
// Throws std::runtime_error naming the file on failure.
void write_ppm(const std::string& path, const Frame& frame);

}  // namespace tsswarm::runtime::camera
