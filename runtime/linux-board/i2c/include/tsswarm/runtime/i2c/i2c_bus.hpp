#pragma once
// The I2C bus layer (AP_HAL style): one virtual primitive, `transfer()`, a
// combined write-then-read with one 7-bit device address, and plain helpers
// on top. Drivers receive their bus in the constructor. Implementations:
// LinuxI2cBus (/dev/i2c-N), SocketI2cBus (bench/HIL bus over a UNIX socket),
// FakeI2cBus (register models, fault injection; tests).
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace tsswarm::runtime::i2c {

enum class I2cErrc : std::uint8_t {
  ok = 0,
  nack,              // the device did not acknowledge (absent, busy, refused)
  timeout,           // the transfer did not complete in time
  bus_error,         // arbitration lost, SDA/SCL stuck, protocol error
  invalid_argument,  // bad address or length (caller bug; nothing was sent)
  io,                // any other failure (closed bus, socket/server gone, ...)
};

std::string_view i2c_errc_name(I2cErrc e);

// Outcome of one transfer. `sys_errno` is the errno reported by the OS (0 if
// none); `detail` is a human-readable text (strerror, device, what failed).
struct I2cResult {
  I2cErrc code = I2cErrc::ok;
  int sys_errno = 0;
  std::string detail;

  bool ok() const { return code == I2cErrc::ok; }
  explicit operator bool() const { return ok(); }
  // "nack: /dev/i2c-3 addr 0x20: Remote I/O error (errno 121)"
  std::string message() const;

  static I2cResult success() { return {}; }
  static I2cResult failure(I2cErrc c, std::string text, int err = 0) { return {c, err, std::move(text)}; }
};

class I2cBus {
 public:
  virtual ~I2cBus() = default;
  // One bus transaction with the device at 7-bit address `addr` (0x03..0x77):
  //   tx non-empty, rx empty : S addr+W tx... P
  //   tx empty, rx non-empty : S addr+R rx... P
  //   both                   : S addr+W tx... Sr addr+R rx... P
  // Both empty: invalid_argument. On failure the contents of `rx` are
  // unspecified and must not be used. Implementations are thread-safe: a
  // transfer is atomic with respect to transfers from other threads.
  virtual I2cResult transfer(std::uint8_t addr, std::span<const std::uint8_t> tx,
                             std::span<std::uint8_t> rx) = 0;
  // For messages: "/dev/i2c-3", "unix:/tmp/rab.sock", "fake".
  virtual std::string name() const = 0;
};

// ---- helpers (all one transaction) ----
// S addr+W bytes... P
I2cResult i2c_write(I2cBus& bus, std::uint8_t addr, std::span<const std::uint8_t> bytes);
// S addr+R out... P (continues at the device's current register pointer)
I2cResult i2c_read(I2cBus& bus, std::uint8_t addr, std::span<std::uint8_t> out);
// S addr+W reg value P
I2cResult i2c_write_reg(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::uint8_t value);
// S addr+W reg values... P (values go to reg, reg+1, ... on auto-incrementing devices)
I2cResult i2c_write_regs(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<const std::uint8_t> values);
// S addr+W reg Sr addr+R out... P
I2cResult i2c_read_regs(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<std::uint8_t> out);
// Big-endian 16-bit registers: reg (MSB), reg+1 (LSB), ...
I2cResult i2c_read_be16(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<std::uint16_t> out);

// Argument check shared by the implementations (empty result = fine).
I2cResult i2c_check_args(std::uint8_t addr, std::size_t tx_len, std::size_t rx_len);
inline constexpr std::size_t kI2cMaxTransferBytes = 256;

}  // namespace tsswarm::runtime::i2c
