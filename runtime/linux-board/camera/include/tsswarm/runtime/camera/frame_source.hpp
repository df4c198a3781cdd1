#pragma once
// Where camera frames come from: the V4L2 device (v4l2_source.hpp) or image
// files (file_source.hpp). Not thread-safe; one user.
#include <string>

#include "tsswarm/runtime/camera/frame.hpp"

namespace tsswarm::runtime::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;

  // What the source reads (device path, directory), for messages.
  virtual const std::string& name() const = 0;
  // Opens (or re-opens after close()). false + `error` (naming the device or
  // file and the failing call) if it cannot.
  virtual bool open(std::string& error) = 0;
  virtual bool is_open() const = 0;
  // The newest frame into `out`. false + `error` on any failure (the device
  // vanished, a bad file, a timeout); the caller then closes and later
  // re-opens the source.
  virtual bool read(Frame& out, std::string& error) = 0;
  virtual void close() = 0;
};

}  // namespace tsswarm::runtime::camera
