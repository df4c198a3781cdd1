// The bus helpers (i2c_bus.hpp).
#include "tsswarm/runtime/i2c/i2c_bus.hpp"

#include <array>
#include <cstdio>
#include <vector>

namespace tsswarm::runtime::i2c {

std::string_view i2c_errc_name(I2cErrc e) {
  switch (e) {
    case I2cErrc::ok: return "ok";
    case I2cErrc::nack: return "nack";
    case I2cErrc::timeout: return "timeout";
    case I2cErrc::bus_error: return "bus error";
    case I2cErrc::invalid_argument: return "invalid argument";
    case I2cErrc::io: return "i/o error";
  }
  return "?";
}

std::string I2cResult::message() const {
  std::string s(i2c_errc_name(code));
  if (!detail.empty()) s += ": " + detail;
  if (sys_errno != 0) s += " (errno " + std::to_string(sys_errno) + ")";
  return s;
}

I2cResult i2c_check_args(std::uint8_t addr, std::size_t tx_len, std::size_t rx_len) {
  char a[8];
  std::snprintf(a, sizeof a, "0x%02x", static_cast<unsigned>(addr));
  if (addr < 0x03 || addr > 0x77)
    return I2cResult::failure(I2cErrc::invalid_argument, std::string("address ") + a + " is not a 7-bit device address");
  if (tx_len == 0 && rx_len == 0)
    return I2cResult::failure(I2cErrc::invalid_argument, std::string("empty transfer to ") + a);
  if (tx_len > kI2cMaxTransferBytes || rx_len > kI2cMaxTransferBytes)
    return I2cResult::failure(I2cErrc::invalid_argument, std::string("transfer to ") + a + " longer than " +
                                                             std::to_string(kI2cMaxTransferBytes) + " bytes");
  return {};
}

I2cResult i2c_write(I2cBus& bus, std::uint8_t addr, std::span<const std::uint8_t> bytes) {
  return bus.transfer(addr, bytes, {});
}

I2cResult i2c_read(I2cBus& bus, std::uint8_t addr, std::span<std::uint8_t> out) {
  return bus.transfer(addr, {}, out);
}

I2cResult i2c_write_reg(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::uint8_t value) {
  const std::array<std::uint8_t, 2> b{reg, value};
  return bus.transfer(addr, b, {});
}

I2cResult i2c_write_regs(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<const std::uint8_t> values) {
  std::vector<std::uint8_t> b;
  b.reserve(values.size() + 1);
  b.push_back(reg);
  b.insert(b.end(), values.begin(), values.end());
  return bus.transfer(addr, b, {});
}

I2cResult i2c_read_regs(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<std::uint8_t> out) {
  const std::array<std::uint8_t, 1> p{reg};
  return bus.transfer(addr, p, out);
}

I2cResult i2c_read_be16(I2cBus& bus, std::uint8_t addr, std::uint8_t reg, std::span<std::uint16_t> out) {
  std::vector<std::uint8_t> raw(out.size() * 2);
  I2cResult r = i2c_read_regs(bus, addr, reg, raw);
  if (!r) return r;
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]);
  return r;
}

}  // namespace tsswarm::runtime::i2c
