// I2C through i2c-dev (linux_i2c_bus.hpp).
#include "tsswarm/runtime/i2c/linux_i2c_bus.hpp"

#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace tsswarm::runtime::i2c {

I2cErrc i2c_errc_from_errno(int err) {
  switch (err) {
    case ENXIO:
    case EREMOTEIO: return I2cErrc::nack;
    case ETIMEDOUT: return I2cErrc::timeout;
    case EAGAIN:
    case EBUSY:
    case EPROTO:
    case EIO: return I2cErrc::bus_error;
    case EINVAL:
    case EOPNOTSUPP: return I2cErrc::invalid_argument;
    default: return I2cErrc::io;
  }
}

LinuxI2cBus::LinuxI2cBus(std::string device_path) : path_(std::move(device_path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    throw std::runtime_error("I2C bus " + path_ + ": cannot open: " + std::strerror(e));
  }
  unsigned long funcs = 0;
  if (::ioctl(fd_, I2C_FUNCS, &funcs) < 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("I2C bus " + path_ + ": not an i2c-dev adapter (I2C_FUNCS): " + std::strerror(e));
  }
  if ((funcs & I2C_FUNC_I2C) == 0) {
    ::close(fd_);
    fd_ = -1;
    throw std::runtime_error("I2C bus " + path_ + ": adapter does not support plain I2C transfers (I2C_RDWR)");
  }
}

LinuxI2cBus::~LinuxI2cBus() {
  if (fd_ >= 0) ::close(fd_);
}

I2cResult LinuxI2cBus::transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (I2cResult r = i2c_check_args(addr, tx.size(), rx.size()); !r) return r;
  i2c_msg msgs[2];
  unsigned n = 0;
  if (!tx.empty()) {
    // i2c-dev does not write through buf for a write message.
    msgs[n++] = {addr, 0, static_cast<__u16>(tx.size()), const_cast<__u8*>(tx.data())};
  }
  if (!rx.empty()) msgs[n++] = {addr, I2C_M_RD, static_cast<__u16>(rx.size()), rx.data()};
  i2c_rdwr_ioctl_data data{msgs, n};
  std::lock_guard lock(mu_);
  if (::ioctl(fd_, I2C_RDWR, &data) < 0) {
    const int e = errno;
    char a[8];
    std::snprintf(a, sizeof a, "0x%02x", static_cast<unsigned>(addr));
    return I2cResult::failure(i2c_errc_from_errno(e), path_ + " addr " + a + ": " + std::strerror(e), e);
  }
  return {};
}

}  // namespace tsswarm::runtime::i2c
