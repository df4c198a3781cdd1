#pragma once
// hal::OmniCamera on the robot: a FrameSource plus the BlobDetector, driven
// synchronously by the runtime's loop. Once per 100 ms step, in the sense
// phase, the loop calls sense(): it reads the newest frame, detects its blobs
// and publishes them; blobs() then returns exactly that step's blobs until the
// next sense() (the controller runs in the same thread, so no locking).
//
// Faults: when the source cannot be opened or a read fails, the step reports
// no blobs (never the previous step's), degraded() becomes true and
// last_error() says what failed (naming the device or file); the source is
// closed and re-opened every `reopen_interval_steps` steps; the first good
// frame clears degraded(). last_error() keeps the last message after
// recovery (error_count() counts failures).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/frame_source.hpp"

namespace tsswarm::runtime::camera {

struct BoardCameraOptions {
  int reopen_interval_steps = 10;  // steps between re-open attempts (1 s)
};

class BoardCamera final : public hal::OmniCamera {
 public:
  // Throws CalibrationError if `cal` is invalid and std::invalid_argument if
  // `source` is null or an option is out of range. Does not open the source
  // (the first sense() does).
  BoardCamera(std::unique_ptr<FrameSource> source, const CameraCalibration& cal, BoardCameraOptions options = {});

  // The sense phase: one frame -> this step's blobs. Returns !degraded().
  bool sense();

  std::span<const hal::Blob> blobs() const override { return blobs_; }
  bool degraded() const { return degraded_; }
  const std::string& last_error() const { return last_error_; }

  std::uint64_t frames() const { return frames_; }        // frames detected
  std::uint64_t error_count() const { return errors_; }   // failed opens + reads
  std::uint64_t reopens() const { return reopens_; }      // successful re-opens after a failure
  const FrameSource& source() const { return *source_; }

 private:
  void fail(const std::string& message);

  std::unique_ptr<FrameSource> source_;
  BlobDetector detector_;
  BoardCameraOptions opt_;
  Frame frame_;
  std::vector<hal::Blob> blobs_;
  bool degraded_ = false;
  bool ever_failed_ = false;
  int steps_until_reopen_ = 0;
  std::string last_error_;
  std::uint64_t frames_ = 0, errors_ = 0, reopens_ = 0;
};

}  // namespace tsswarm::runtime::camera
