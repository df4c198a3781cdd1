#pragma once
// A serial device (the XBee's USB adapter, or a pseudo-terminal in tests),
// raw 8N1, no flow control, at a configurable baud rate.
#include <string>

#include "tsswarm/coordinator/byte_stream.hpp"

namespace tsswarm::coordinator {

class SerialPort final : public ByteStream {
 public:
  // Opens and configures `path`. Throws DeviceError naming the path (missing,
  // no permission, not a terminal, unsupported baud).
  SerialPort(std::string path, unsigned baud);
  ~SerialPort() override;
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  void write(std::span<const std::uint8_t> bytes) override;
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override;
  std::string name() const override { return path_; }

  static bool baud_supported(unsigned baud);

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace tsswarm::coordinator
