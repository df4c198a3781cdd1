// SerialPort (termios) over a pseudo-terminal pair.
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tsswarm/lb/link/link_error.hpp"
#include "tsswarm/lb/link/serial_port.hpp"

namespace tsswarm::lb {
namespace {

struct Pty {
  Pty() {
    master = posix_openpt(O_RDWR | O_NOCTTY);
    EXPECT_GE(master, 0);
    EXPECT_EQ(grantpt(master), 0);
    EXPECT_EQ(unlockpt(master), 0);
    char name[128];
    EXPECT_EQ(ptsname_r(master, name, sizeof name), 0);
    path = name;
  }
  ~Pty() { ::close(master); }
  std::vector<std::uint8_t> read_master(std::size_t n, int timeout_ms) const {
    std::vector<std::uint8_t> out;
    while (out.size() < n) {
      pollfd pf{master, POLLIN, 0};
      if (poll(&pf, 1, timeout_ms) <= 0) break;
      std::uint8_t b[512];
      const ssize_t r = ::read(master, b, sizeof b);
      if (r <= 0) break;
      out.insert(out.end(), b, b + r);
    }
    return out;
  }
  int master = -1;
  std::string path;
};

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const LinkError& e) {
    return e.what();
  }
  return "";
}

TEST(LbLinkSerialPort, MissingDeviceIsNamed) {
  const std::string e = error_of([] { SerialPort p(SerialConfig{"/nonexistent/ttyX9"}); });
  EXPECT_NE(e.find("serial /nonexistent/ttyX9: open"), std::string::npos) << e;
}

TEST(LbLinkSerialPort, NotATtyIsNamed) {
  const std::string e = error_of([] { SerialPort p(SerialConfig{"/dev/null"}); });
  EXPECT_NE(e.find("/dev/null: not a serial line"), std::string::npos) << e;
}

TEST(LbLinkSerialPort, EmptyPathRejected) {
  const std::string e = error_of([] { SerialPort p(SerialConfig{""}); });
  EXPECT_NE(e.find("no device path"), std::string::npos) << e;
}

TEST(LbLinkSerialPort, UnsupportedBaudIsNamed) {
  Pty pty;
  const std::string e = error_of([&] { SerialPort p(SerialConfig{pty.path, 12345}); });
  EXPECT_NE(e.find("unsupported baud rate 12345"), std::string::npos) << e;
  EXPECT_NE(e.find(pty.path), std::string::npos) << e;
}

TEST(LbLinkSerialPort, EveryByteValuePassesRawBothWays) {
  Pty pty;
  SerialPort port(SerialConfig{pty.path});
  EXPECT_EQ(port.name(), "serial " + pty.path);
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  // host -> device: no CR/LF translation, no echo
  port.write(all);
  EXPECT_EQ(pty.read_master(256, 1000), all);
  // device -> host
  ASSERT_EQ(::write(pty.master, all.data(), all.size()), 256);
  std::vector<std::uint8_t> got;
  for (int tries = 0; tries < 100 && got.size() < 256; ++tries) {
    std::uint8_t b[300];
    const std::size_t n = port.read_some(b, 200);
    got.insert(got.end(), b, b + n);
  }
  EXPECT_EQ(got, all);
  // nothing was echoed back to the device side
  EXPECT_TRUE(pty.read_master(1, 20).empty());
}

TEST(LbLinkSerialPort, ReadTimesOutWithNothing) {
  Pty pty;
  SerialPort port(SerialConfig{pty.path});
  std::uint8_t b[8];
  EXPECT_EQ(port.read_some(b, 0), 0u);
  EXPECT_EQ(port.read_some(b, 30), 0u);
}

TEST(LbLinkSerialPort, BaudRatesMapped) {
  EXPECT_EQ(baud_to_speed(115200, "x"), static_cast<unsigned>(B115200));
  EXPECT_EQ(baud_to_speed(9600, "x"), static_cast<unsigned>(B9600));
  EXPECT_THROW(baud_to_speed(0, "x"), LinkError);
}

}  // namespace
}  // namespace tsswarm::lb
