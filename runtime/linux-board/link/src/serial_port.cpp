// serial_port.cpp: see serial_port.hpp.
#include "tsswarm/lb/link/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "tsswarm/lb/link/link_error.hpp"

namespace tsswarm::lb {

unsigned baud_to_speed(int baud, const std::string& device) {
  switch (baud) {
    case 9600: return B9600;
    case 19200: return B19200;
    case 38400: return B38400;
    case 57600: return B57600;
    case 115200: return B115200;
    case 230400: return B230400;
    case 460800: return B460800;
    case 921600: return B921600;
    default:
      throw LinkError(device + ": unsupported baud rate " + std::to_string(baud) +
                      " (9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600)");
  }
}

SerialPort::SerialPort(SerialConfig cfg) : cfg_(std::move(cfg)), name_("serial " + cfg_.path) {
  if (cfg_.path.empty()) throw LinkError("serial: no device path configured");
  const speed_t speed = baud_to_speed(cfg_.baud, name_);
  fd_ = ::open(cfg_.path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) throw_errno(name_ + ": open");
  termios t{};
  if (tcgetattr(fd_, &t) != 0) {
    const int e = errno;
    ::close(fd_);
    errno = e;
    throw_errno(name_ + ": not a serial line (tcgetattr)");
  }
  cfmakeraw(&t);          // 8 data bits, no parity, no echo, no translation
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | CRTSCTS);
  t.c_cflag |= CLOCAL | CREAD;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  cfsetispeed(&t, speed);
  cfsetospeed(&t, speed);
  if (tcsetattr(fd_, TCSANOW, &t) != 0) {
    const int e = errno;
    ::close(fd_);
    errno = e;
    throw_errno(name_ + ": tcsetattr");
  }
}

SerialPort::~SerialPort() {
  if (fd_ >= 0) ::close(fd_);
}

void SerialPort::write(std::span<const std::uint8_t> bytes) {
  std::size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t w = ::write(fd_, bytes.data() + off, bytes.size() - off);
    if (w > 0) {
      off += static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno != EAGAIN) throw_errno(name_ + ": write");
    pollfd pf{fd_, POLLOUT, 0};
    const int r = ::poll(&pf, 1, cfg_.write_timeout_ms);
    if (r < 0 && errno != EINTR) throw_errno(name_ + ": poll");
    if (r == 0) throw LinkError(name_ + ": write timed out after " + std::to_string(cfg_.write_timeout_ms) + " ms");
    if ((pf.revents & (POLLERR | POLLHUP)) != 0) throw LinkError(name_ + ": device hung up");
  }
}

std::size_t SerialPort::read_some(std::span<std::uint8_t> buf, int timeout_ms) {
  if (buf.empty()) return 0;
  for (;;) {
    const ssize_t r = ::read(fd_, buf.data(), buf.size());
    if (r > 0) return static_cast<std::size_t>(r);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0 && errno != EAGAIN) throw_errno(name_ + ": read");
    // r == 0 on a tty in non-blocking raw mode means "nothing yet".
    pollfd pf{fd_, POLLIN, 0};
    const int p = ::poll(&pf, 1, timeout_ms < 0 ? 0 : timeout_ms);
    if (p < 0) {
      if (errno == EINTR) return 0;
      throw_errno(name_ + ": poll");
    }
    if (p == 0) return 0;
    if ((pf.revents & POLLIN) == 0 && (pf.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0)
      throw LinkError(name_ + ": device hung up");
    timeout_ms = 0;  // data is there: read it without waiting again
    const ssize_t r2 = ::read(fd_, buf.data(), buf.size());
    if (r2 > 0) return static_cast<std::size_t>(r2);
    if (r2 < 0 && errno != EAGAIN && errno != EINTR) throw_errno(name_ + ": read");
    return 0;
  }
}

}  // namespace tsswarm::lb
