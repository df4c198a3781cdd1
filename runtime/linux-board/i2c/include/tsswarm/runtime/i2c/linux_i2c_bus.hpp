#pragma once
// I2C through the Linux i2c-dev interface (/dev/i2c-N, ioctl I2C_RDWR: a
// combined transfer is one transaction with a repeated START).
#include <mutex>
#include <string>

#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

class LinuxI2cBus final : public I2cBus {
 public:
  // Opens `device_path` (e.g. "/dev/i2c-3"); throws std::runtime_error naming
  // the path and errno text when it cannot be opened or is not an I2C adapter.
  explicit LinuxI2cBus(std::string device_path);
  ~LinuxI2cBus() override;
  LinuxI2cBus(const LinuxI2cBus&) = delete;
  LinuxI2cBus& operator=(const LinuxI2cBus&) = delete;

  I2cResult transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  std::string name() const override { return path_; }

 private:
  std::string path_;
  std::mutex mu_;
  int fd_ = -1;
};

// Maps an errno of an i2c-dev transfer to the error kind (Linux
// Documentation/i2c/fault-codes): ENXIO/EREMOTEIO -> nack, ETIMEDOUT -> timeout,
// EAGAIN (arbitration lost) / EBUSY / EPROTO / EIO -> bus_error, others -> io.
I2cErrc i2c_errc_from_errno(int err);

}  // namespace tsswarm::runtime::i2c
