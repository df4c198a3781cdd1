#pragma once
// Capture through OpenCV's videoio (host builds only: the armhf tree has only
// OpenCV core and imgproc, so the robot build keeps V4l2FrameSource; see
// docs/runtime/camera.md). Built when CMake finds OpenCV with videoio; then
// the target tsswarm::lb_camera_opencv exists and defines
// TSSWARM_CAMERA_HAVE_OPENCV=1 for its users.
//
// The path is
//   - a device (a path starting with "/dev/", e.g. /dev/video0): opened with
//     cv::CAP_V4L2, asking for the configured width x height; a device that
//     gives another size is refused at open();
//   - anything else: a video file (e.g. an MJPG .avi) or an image sequence
//     pattern (e.g. "frames/%04d.png"), opened with cv::CAP_FFMPEG. At the end,
//     with `loop` the source starts again from the first frame, without it
//     read() fails ("end of frames").
// Each frame (BGR, or grey / BGRA, from OpenCV) is converted to the camera's
// rgb24 Frame. Frames are never resized: one of another size than the
// configured one is an error naming the source and both sizes.
//
// Errors follow FrameSource (false + a message naming the path and the failing
// call); OpenCV exceptions are caught and reported the same way, so
// BoardCamera's degraded flag and re-open logic work unchanged.
#include <cstdint>
#include <memory>
#include <string>

#include "tsswarm/runtime/camera/frame_source.hpp"

namespace tsswarm::runtime::camera {

struct OpenCvOptions {
  int width_px = 352;   // the calibration's image size
  int height_px = 288;
  bool loop = true;     // files: restart after the last frame
  int device_buffers = 2;  // CAP_PROP_BUFFERSIZE on devices (fewer = fresher frames)
};

class OpenCvFrameSource final : public FrameSource {
 public:
  // std::invalid_argument (naming the path) on a non-positive size or buffer count.
  explicit OpenCvFrameSource(std::string path, OpenCvOptions options = {});
  ~OpenCvFrameSource() override;
  OpenCvFrameSource(const OpenCvFrameSource&) = delete;
  OpenCvFrameSource& operator=(const OpenCvFrameSource&) = delete;

  const std::string& name() const override { return path_; }
  bool open(std::string& error) override;
  bool is_open() const override;
  bool read(Frame& out, std::string& error) override;
  void close() override;

  // True if the path is opened as a V4L2 device (starts with "/dev/").
  bool is_device() const { return device_; }
  std::uint64_t frames_read() const { return frames_read_; }

 private:
  struct Impl;  // cv::VideoCapture and a scratch cv::Mat (OpenCV stays out of this header)
  bool open_capture(std::string& error);
  bool fail(std::string& error, const std::string& what);

  std::string path_;
  OpenCvOptions opt_;
  bool device_;
  std::unique_ptr<Impl> impl_;
  std::uint64_t frames_read_ = 0;
};

}  // namespace tsswarm::runtime::camera
