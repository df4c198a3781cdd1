// hal::OmniCamera on the robot (board_camera.hpp).
#include "tsswarm/runtime/camera/board_camera.hpp"

#include <stdexcept>

namespace tsswarm::runtime::camera {

BoardCamera::BoardCamera(std::unique_ptr<FrameSource> source, const CameraCalibration& cal,
                         BoardCameraOptions options)
    : source_(std::move(source)), detector_(cal), opt_(options) {
  if (!source_) throw std::invalid_argument("BoardCamera: no frame source");
  if (opt_.reopen_interval_steps < 1) throw std::invalid_argument("BoardCamera: reopen_interval_steps must be >= 1");
}

void BoardCamera::fail(const std::string& message) {
  blobs_.clear();
  degraded_ = true;
  ever_failed_ = true;
  last_error_ = "camera degraded: " + message;
  ++errors_;
  source_->close();
  steps_until_reopen_ = opt_.reopen_interval_steps;
}

bool BoardCamera::sense() {
  blobs_.clear();  // nothing from an earlier step survives
  if (!source_->is_open()) {
    if (steps_until_reopen_ > 0) {
      --steps_until_reopen_;
      if (steps_until_reopen_ > 0) return false;  // still degraded, waiting
    }
    std::string err;
    if (!source_->open(err)) {
      fail(err);
      return false;
    }
    if (ever_failed_) ++reopens_;
  }
  std::string err;
  if (!source_->read(frame_, err)) {
    fail(err);
    return false;
  }
  try {
    detector_.detect(frame_, blobs_);
  } catch (const std::invalid_argument& e) {
    fail(source_->name() + ": " + e.what());
    return false;
  }
  ++frames_;
  degraded_ = false;
  return true;
}

}  // namespace tsswarm::runtime::camera
