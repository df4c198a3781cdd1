#pragma once
// A ByteStream over a file descriptor the test owns (the master side of a
// pseudo-terminal), and a pty pair.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <string>

#include "tsswarm/coordinator/byte_stream.hpp"

namespace tsswarm::coordinator::test {

class FdStream final : public ByteStream {
 public:
  explicit FdStream(int fd) : fd_(fd) {}
  void write(std::span<const std::uint8_t> bytes) override {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
      } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
        throw DeviceError("pty master: write failed");
      } else {
        pollfd p{fd_, POLLOUT, 0};
        (void)::poll(&p, 1, 100);
      }
    }
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0 || (p.revents & POLLIN) == 0) return 0;
    const ssize_t n = ::read(fd_, out.data(), out.size());
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  std::string name() const override { return "pty master"; }

 private:
  int fd_;
};

// A pseudo-terminal: the master (the test's end, raw, non-blocking) and the
// slave's path (what the coordinator opens as its serial port).
struct Pty {
  Pty() {
    master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) throw DeviceError("no pseudo-terminal");
    slave_path = ::ptsname(master);
    termios tio{};
    ::tcgetattr(master, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(master, TCSANOW, &tio);
  }
  ~Pty() {
    if (master >= 0) ::close(master);
  }
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;
  int master = -1;
  std::string slave_path;
};

}  // namespace tsswarm::coordinator::test
