// Capture through OpenCV videoio, host builds (opencv_source.hpp).
#include "tsswarm/runtime/camera/opencv_source.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <stdexcept>

namespace tsswarm::runtime::camera {

struct OpenCvFrameSource::Impl {
  cv::VideoCapture cap;
  cv::Mat mat;
};

namespace {

std::string size_text(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

OpenCvFrameSource::OpenCvFrameSource(std::string path, OpenCvOptions options)
    : path_(std::move(path)), opt_(options), device_(path_.rfind("/dev/", 0) == 0), impl_(std::make_unique<Impl>()) {
  if (opt_.width_px <= 0 || opt_.height_px <= 0)
    throw std::invalid_argument(path_ + ": OpenCV frame size must be positive");
  if (opt_.device_buffers < 1) throw std::invalid_argument(path_ + ": OpenCV device buffers must be >= 1");
}

OpenCvFrameSource::~OpenCvFrameSource() { close(); }

bool OpenCvFrameSource::is_open() const { return impl_->cap.isOpened(); }

void OpenCvFrameSource::close() {
  try {
    impl_->cap.release();
  } catch (const cv::Exception&) {
    // Nothing to report: the capture is gone either way.
  }
}

bool OpenCvFrameSource::fail(std::string& error, const std::string& what) {
  error = path_ + ": " + what;
  close();
  return false;
}

bool OpenCvFrameSource::open_capture(std::string& error) {
  close();
  cv::VideoCapture& cap = impl_->cap;
  if (device_) {
    if (!cap.open(path_, cv::CAP_V4L2)) return fail(error, "cannot open the camera device (OpenCV, CAP_V4L2)");
    cap.set(cv::CAP_PROP_FRAME_WIDTH, opt_.width_px);
    cap.set(cv::CAP_PROP_FRAME_HEIGHT, opt_.height_px);
    cap.set(cv::CAP_PROP_BUFFERSIZE, opt_.device_buffers);
    const int w = static_cast<int>(std::lround(cap.get(cv::CAP_PROP_FRAME_WIDTH)));
    const int h = static_cast<int>(std::lround(cap.get(cv::CAP_PROP_FRAME_HEIGHT)));
    if (w != opt_.width_px || h != opt_.height_px)
      return fail(error, "the device gives " + size_text(w, h) + ", not the configured " +
                             size_text(opt_.width_px, opt_.height_px) + " (OpenCV source does not resize)");
  } else if (!cap.open(path_, cv::CAP_FFMPEG)) {
    // FFmpeg alone (files and printf-style image sequences): CAP_ANY would
    // also try GStreamer, whose plugin scan is slow and leaks (libusb).
    return fail(error, "cannot open the video file or image sequence (OpenCV, CAP_FFMPEG)");
  }
  return true;
}

bool OpenCvFrameSource::open(std::string& error) {
  try {
    return open_capture(error);
  } catch (const cv::Exception& e) {
    return fail(error, std::string("OpenCV error while opening: ") + e.what());
  }
}

bool OpenCvFrameSource::read(Frame& out, std::string& error) {
  if (!is_open()) {
    error = path_ + ": frame source is not open";
    return false;
  }
  cv::Mat& m = impl_->mat;
  try {
    if (!impl_->cap.read(m) || m.empty()) {
      if (device_) return fail(error, "VideoCapture::read failed (camera gone?)");
      if (!opt_.loop) return fail(error, "end of frames (" + std::to_string(frames_read_) + " read, loop off)");
      // Start the file or sequence again from its first frame.
      if (!open_capture(error)) return false;
      if (!impl_->cap.read(m) || m.empty()) return fail(error, "VideoCapture::read failed (no frame after restart)");
    }
    if (m.depth() != CV_8U || (m.channels() != 1 && m.channels() != 3 && m.channels() != 4))
      return fail(error, "unsupported frame type from OpenCV (" + std::to_string(m.channels()) +
                             " channels, depth " + std::to_string(m.depth()) + "; expected 8-bit BGR, BGRA or grey)");
    if (m.cols != opt_.width_px || m.rows != opt_.height_px)
      return fail(error, "frame is " + size_text(m.cols, m.rows) + ", not the configured " +
                             size_text(opt_.width_px, opt_.height_px) + " (OpenCV source does not resize)");
    out.resize(m.cols, m.rows, PixelFormat::rgb24);
    cv::Mat rgb(m.rows, m.cols, CV_8UC3, out.data.data());  // writes straight into the Frame
    const int code = m.channels() == 3 ? cv::COLOR_BGR2RGB : (m.channels() == 4 ? cv::COLOR_BGRA2RGB : cv::COLOR_GRAY2RGB);
    cv::cvtColor(m, rgb, code);
    if (rgb.data != out.data.data()) return fail(error, "internal error: OpenCV reallocated the frame buffer");
  } catch (const cv::Exception& e) {
    return fail(error, std::string("OpenCV error while reading: ") + e.what());
  }
  ++frames_read_;
  return true;
}

}  // namespace tsswarm::runtime::camera
