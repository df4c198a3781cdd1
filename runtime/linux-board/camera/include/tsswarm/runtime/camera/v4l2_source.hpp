#pragma once
// Capture straight from a V4L2 device (ioctl + mmap streaming, YUYV), the
// robot's USB camera (/dev/video1 on the original image; the path is
// configuration). No OpenCV videoio: the armhf build has only OpenCV's core
// and imgproc, and the project does not need them either.
//
// read() returns the newest frame: it dequeues every buffer the driver has
// filled since the last call (non-blocking), keeps the last one and re-queues
// the others; if none is ready it waits up to `frame_timeout_ms` (poll) for
// one. Frames come out as PixelFormat::yuyv. Errors (ENODEV when the camera is unplugged, EIO, a timeout) name the
// device and the call.
#include <cstdint>
#include <string>
#include <vector>

#include "tsswarm/runtime/camera/frame_source.hpp"

namespace tsswarm::runtime::camera {

struct V4l2Options {
  int width_px = 352;
  int height_px = 288;
  int buffers = 4;            // mmap buffers requested
  int frame_timeout_ms = 50;  // wait for a frame when none is ready
};

class V4l2FrameSource final : public FrameSource {
 public:
  explicit V4l2FrameSource(std::string device_path, V4l2Options options = {});
  ~V4l2FrameSource() override;
  V4l2FrameSource(const V4l2FrameSource&) = delete;
  V4l2FrameSource& operator=(const V4l2FrameSource&) = delete;

  const std::string& name() const override { return path_; }
  bool open(std::string& error) override;
  bool is_open() const override { return fd_ >= 0; }
  bool read(Frame& out, std::string& error) override;
  void close() override;

 private:
  struct Buffer {
    void* start = nullptr;
    std::size_t length = 0;
  };
  bool fail(std::string& error, const std::string& what, int err);

  std::string path_;
  V4l2Options opt_;
  int fd_ = -1;
  bool streaming_ = false;
  std::vector<Buffer> buffers_;
  std::uint32_t bytes_per_line_ = 0;
};

}  // namespace tsswarm::runtime::camera
