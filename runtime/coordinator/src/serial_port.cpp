#include "tsswarm/coordinator/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace tsswarm::coordinator {
namespace {

constexpr int kWriteStallMs = 5000;  // a device that takes no byte for this long is stuck

bool speed_of(unsigned baud, speed_t& s) {
  switch (baud) {
    case 1200: s = B1200; return true;
    case 2400: s = B2400; return true;
    case 4800: s = B4800; return true;
    case 9600: s = B9600; return true;
    case 19200: s = B19200; return true;
    case 38400: s = B38400; return true;
    case 57600: s = B57600; return true;
    case 115200: s = B115200; return true;
#ifdef B230400
    case 230400: s = B230400; return true;
#endif
    default: return false;
  }
}

std::string sys_error(const std::string& path, const std::string& what, int err) {
  return path + ": " + what + ": " + std::strerror(err);
}

}  // namespace

bool SerialPort::baud_supported(unsigned baud) {
  speed_t s{};
  return speed_of(baud, s);
}

SerialPort::SerialPort(std::string path, unsigned baud) : path_(std::move(path)) {
  speed_t speed{};
  if (!speed_of(baud, speed)) throw DeviceError(path_ + ": unsupported baud rate " + std::to_string(baud));
  fd_ = ::open(path_.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    const int err = errno;
    throw DeviceError(sys_error(path_, "cannot open the XBee's serial port", err) +
                      (err == EACCES ? " (is your user in the dialout group?)" : ""));
  }
  termios tio{};
  if (::tcgetattr(fd_, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    throw DeviceError(sys_error(path_, "not a serial device", err));
  }
  ::cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB);
#ifdef CRTSCTS
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS);
#endif
  tio.c_cflag |= CS8 | CREAD | CLOCAL;
  tio.c_cc[VMIN] = 0;
  tio.c_cc[VTIME] = 0;
  if (::cfsetispeed(&tio, speed) != 0 || ::cfsetospeed(&tio, speed) != 0 || ::tcsetattr(fd_, TCSANOW, &tio) != 0) {
    const int err = errno;
    ::close(fd_);
    throw DeviceError(sys_error(path_, "cannot set " + std::to_string(baud) + " baud 8N1", err));
  }
  ::tcflush(fd_, TCIFLUSH);
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) throw DeviceError(sys_error(path_, "write failed", errno));
    pollfd p{fd_, POLLOUT, 0};
    const int r = ::poll(&p, 1, kWriteStallMs);
    if (r < 0 && errno != EINTR) throw DeviceError(sys_error(path_, "poll failed", errno));
    if (r == 0) throw DeviceError(path_ + ": write timed out (the device takes no data)");
    if (r > 0 && (p.revents & (POLLERR | POLLHUP)) != 0 && (p.revents & POLLOUT) == 0)
      throw DeviceError(path_ + ": connection lost");
  }
}

std::size_t SerialPort::read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) {
  if (out.empty()) return 0;
  pollfd p{fd_, POLLIN, 0};
  int r;
  do {
    r = ::poll(&p, 1, static_cast<int>(timeout.count()));
  } while (r < 0 && errno == EINTR);
  if (r < 0) throw DeviceError(sys_error(path_, "poll failed", errno));
  if (r == 0) return 0;
  if ((p.revents & POLLIN) == 0) {
    if ((p.revents & POLLNVAL) != 0) throw DeviceError(path_ + ": not open");
    // A USB adapter that was unplugged (or a pty whose master closed).
    throw DeviceError(path_ + ": the serial device hung up (unplugged?)");
  }
  const ssize_t n = ::read(fd_, out.data(), out.size());
  if (n > 0) return static_cast<std::size_t>(n);
  if (n == 0) {
    if ((p.revents & (POLLHUP | POLLERR)) != 0) throw DeviceError(path_ + ": the serial device hung up (unplugged?)");
    return 0;
  }
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return 0;
  if (errno == EIO) throw DeviceError(path_ + ": the serial device hung up (unplugged?)");
  throw DeviceError(sys_error(path_, "read failed", errno));
}

}  // namespace tsswarm::coordinator
