#pragma once
// Opening a bus from its configuration value (D2's config key, e.g.
// [i2c] bus = "/dev/i2c-3"):
//   "/dev/i2c-N" (any path)  -> LinuxI2cBus
//   "N" (a bus number)       -> LinuxI2cBus("/dev/i2c-N")
//   "unix:/path/to.sock"     -> SocketI2cBus (bench / HIL, docs/runtime/i2c.md)
#include <memory>
#include <string>

#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

// Throws std::runtime_error naming `spec` when it is empty or the device
// cannot be opened. A socket bus connects lazily (no error here if the server
// is not up yet; transfers then fail with I2cErrc::io until it is).
std::unique_ptr<I2cBus> open_i2c_bus(const std::string& spec);

}  // namespace tsswarm::runtime::i2c
