#pragma once
// SerialPort: a termios serial line as a ByteTransport. Raw 8N1, no flow
// control, non-blocking descriptor with poll() for the bounded waits.
#include <string>

#include "tsswarm/lb/link/byte_transport.hpp"

namespace tsswarm::lb {

struct SerialConfig {
  std::string path;             // e.g. /dev/ttyS0 on the Overo (configuration)
  int baud = 115200;            // one of 9600 ... 921600 (standard rates)
  int write_timeout_ms = 200;   // a write that cannot drain this long fails
};

class SerialPort final : public ByteTransport {
 public:
  // Opens and configures the line; LinkError ("serial <path>: ...") when the
  // device cannot be opened, is not a tty, or the baud rate is unsupported.
  explicit SerialPort(SerialConfig cfg);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read_some(std::span<std::uint8_t> buf, int timeout_ms) override;
  const std::string& name() const override { return name_; }
  int fd() const { return fd_; }

 private:
  SerialConfig cfg_;
  std::string name_;
  int fd_ = -1;
};

// The termios speed constant for a baud rate; LinkError naming `device` if
// the rate is not one of the standard ones.
unsigned baud_to_speed(int baud, const std::string& device);

}  // namespace tsswarm::lb
