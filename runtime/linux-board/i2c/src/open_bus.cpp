// Opening a bus from its configuration value (open_bus.hpp).
#include "tsswarm/runtime/i2c/open_bus.hpp"

#include <stdexcept>

#include "tsswarm/runtime/i2c/linux_i2c_bus.hpp"
#include "tsswarm/runtime/i2c/socket_i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

std::unique_ptr<I2cBus> open_i2c_bus(const std::string& spec) {
  if (spec.empty()) throw std::runtime_error("I2C bus: empty bus specification");
  if (spec.rfind("unix:", 0) == 0) return std::make_unique<SocketI2cBus>(spec.substr(5));
  if (spec.find_first_not_of("0123456789") == std::string::npos) {
    if (spec.size() > 3) throw std::runtime_error("I2C bus `" + spec + "`: bus number out of range");
    return std::make_unique<LinuxI2cBus>("/dev/i2c-" + spec);
  }
  return std::make_unique<LinuxI2cBus>(spec);
}

}  // namespace tsswarm::runtime::i2c
