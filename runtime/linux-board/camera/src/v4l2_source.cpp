// V4L2 capture, mmap streaming, YUYV (v4l2_source.hpp).
#include "tsswarm/runtime/camera/v4l2_source.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tsswarm::runtime::camera {
namespace {

int xioctl(int fd, unsigned long request, void* arg) {
  int r = 0;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

}  // namespace

V4l2FrameSource::V4l2FrameSource(std::string device_path, V4l2Options options)
    : path_(std::move(device_path)), opt_(options) {
  if (opt_.width_px <= 0 || opt_.width_px % 2 != 0 || opt_.height_px <= 0)
    throw std::invalid_argument(path_ + ": V4L2 frame size must be positive with an even width");
  if (opt_.buffers < 2 || opt_.buffers > 32) throw std::invalid_argument(path_ + ": V4L2 buffers must be in [2, 32]");
  if (opt_.frame_timeout_ms < 0) throw std::invalid_argument(path_ + ": V4L2 frame timeout must be >= 0 ms");
}

V4l2FrameSource::~V4l2FrameSource() { close(); }

bool V4l2FrameSource::fail(std::string& error, const std::string& what, int err) {
  error = path_ + ": " + what + (err != 0 ? std::string(": ") + std::strerror(err) : std::string());
  close();
  return false;
}

bool V4l2FrameSource::open(std::string& error) {
  close();
  fd_ = ::open(path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) return fail(error, "cannot open the camera device", errno);

  v4l2_capability cap{};
  if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) == -1) return fail(error, "VIDIOC_QUERYCAP failed (not a V4L2 device?)", errno);
  const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  if ((caps & V4L2_CAP_VIDEO_CAPTURE) == 0) return fail(error, "not a video capture device", 0);
  if ((caps & V4L2_CAP_STREAMING) == 0) return fail(error, "the device does not support streaming I/O", 0);

  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = static_cast<std::uint32_t>(opt_.width_px);
  fmt.fmt.pix.height = static_cast<std::uint32_t>(opt_.height_px);
  fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  fmt.fmt.pix.field = V4L2_FIELD_ANY;
  if (xioctl(fd_, VIDIOC_S_FMT, &fmt) == -1) return fail(error, "VIDIOC_S_FMT (YUYV) failed", errno);
  if (fmt.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV) return fail(error, "the device does not deliver YUYV", 0);
  if (fmt.fmt.pix.width != static_cast<std::uint32_t>(opt_.width_px) ||
      fmt.fmt.pix.height != static_cast<std::uint32_t>(opt_.height_px))
    return fail(error,
                "the device gives " + std::to_string(fmt.fmt.pix.width) + "x" + std::to_string(fmt.fmt.pix.height) +
                    ", not the configured " + std::to_string(opt_.width_px) + "x" + std::to_string(opt_.height_px),
                0);
  bytes_per_line_ = fmt.fmt.pix.bytesperline != 0 ? fmt.fmt.pix.bytesperline : fmt.fmt.pix.width * 2u;

  v4l2_requestbuffers req{};
  req.count = static_cast<std::uint32_t>(opt_.buffers);
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_, VIDIOC_REQBUFS, &req) == -1) return fail(error, "VIDIOC_REQBUFS (mmap) failed", errno);
  if (req.count < 2) return fail(error, "the device granted fewer than 2 buffers", 0);
  buffers_.assign(req.count, Buffer{});
  for (std::uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (xioctl(fd_, VIDIOC_QUERYBUF, &b) == -1) return fail(error, "VIDIOC_QUERYBUF failed", errno);
    void* m = ::mmap(nullptr, b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, b.m.offset);
    if (m == MAP_FAILED) return fail(error, "mmap of a capture buffer failed", errno);
    buffers_[i] = {m, b.length};
    if (xioctl(fd_, VIDIOC_QBUF, &b) == -1) return fail(error, "VIDIOC_QBUF failed", errno);
  }
  v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_, VIDIOC_STREAMON, &type) == -1) return fail(error, "VIDIOC_STREAMON failed", errno);
  streaming_ = true;
  return true;
}

bool V4l2FrameSource::read(Frame& out, std::string& error) {
  if (fd_ < 0) {
    error = path_ + ": camera is not open";
    return false;
  }
  v4l2_buffer newest{};
  bool have = false;
  for (;;) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (xioctl(fd_, VIDIOC_DQBUF, &b) == 0) {
      if ((b.flags & V4L2_BUF_FLAG_ERROR) != 0 || b.index >= buffers_.size()) {
        if (xioctl(fd_, VIDIOC_QBUF, &b) == -1) return fail(error, "VIDIOC_QBUF failed", errno);
        continue;
      }
      if (have && xioctl(fd_, VIDIOC_QBUF, &newest) == -1) return fail(error, "VIDIOC_QBUF failed", errno);
      newest = b;
      have = true;
      continue;
    }
    if (errno != EAGAIN) return fail(error, "VIDIOC_DQBUF failed (camera gone?)", errno);
    if (have) break;
    pollfd pfd{fd_, POLLIN, 0};
    const int pr = ::poll(&pfd, 1, opt_.frame_timeout_ms);
    if (pr == -1 && errno == EINTR) continue;
    if (pr == -1) return fail(error, "poll failed", errno);
    if (pr == 0) return fail(error, "no frame within " + std::to_string(opt_.frame_timeout_ms) + " ms", 0);
    if ((pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 && (pfd.revents & POLLIN) == 0)
      return fail(error, "the device reported an error (unplugged?)", 0);
  }
  const std::size_t row_bytes = static_cast<std::size_t>(opt_.width_px) * 2u;
  const std::size_t need = static_cast<std::size_t>(bytes_per_line_) * static_cast<std::size_t>(opt_.height_px - 1) + row_bytes;
  const Buffer& buf = buffers_[newest.index];
  if (newest.bytesused < need || buf.length < need) {
    (void)xioctl(fd_, VIDIOC_QBUF, &newest);
    return fail(error, "short frame (" + std::to_string(newest.bytesused) + " bytes)", 0);
  }
  const auto* base = static_cast<const std::uint8_t*>(buf.start);
  // Passed on as YUYV (the detector converts only the pixels it looks at).
  out.resize(opt_.width_px, opt_.height_px, PixelFormat::yuyv);
  for (int row = 0; row < opt_.height_px; ++row)
    std::memcpy(out.data.data() + static_cast<std::size_t>(row) * row_bytes,
                base + static_cast<std::size_t>(row) * bytes_per_line_, row_bytes);
  if (xioctl(fd_, VIDIOC_QBUF, &newest) == -1) return fail(error, "VIDIOC_QBUF failed", errno);
  return true;
}

void V4l2FrameSource::close() {
  if (fd_ >= 0 && streaming_) {
    v4l2_buf_type type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    (void)xioctl(fd_, VIDIOC_STREAMOFF, &type);
  }
  streaming_ = false;
  for (Buffer& b : buffers_)
    if (b.start != nullptr) ::munmap(b.start, b.length);
  buffers_.clear();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

}  // namespace tsswarm::runtime::camera
