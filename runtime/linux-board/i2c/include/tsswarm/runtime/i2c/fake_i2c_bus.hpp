#pragma once
// A fake I2C bus: device models at addresses, fault injection and a log of
// every transfer. Used by the tests and served by tsswarm-i2c-model-server.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

// A device on the fake bus: answers one whole transaction as the real device
// would (ok, or nack for what the real device does not acknowledge). Called
// with the bus lock held (one transaction at a time).
class I2cDeviceModel {
 public:
  virtual ~I2cDeviceModel() = default;
  virtual I2cResult transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) = 0;
};

struct I2cTransferRecord {
  std::uint8_t addr = 0;
  std::vector<std::uint8_t> tx;
  std::vector<std::uint8_t> rx;  // what was read (empty on failure)
  I2cErrc result = I2cErrc::ok;
};

class FakeI2cBus final : public I2cBus {
 public:
  static constexpr int kForever = -1;

  // The bus does not own the models; they must outlive it.
  void attach(std::uint8_t addr, I2cDeviceModel& model);
  void detach(std::uint8_t addr);  // the device disappears (transfers NACK)

  // After `after` more transfers to `addr` have gone through, the next
  // `transfers` ones (kForever: until cleared) fail with `code` (nack,
  // timeout or bus_error) and never reach the model.
  void inject_fault(std::uint8_t addr, I2cErrc code, int transfers = kForever, int after = 0);
  // Every address: e.g. a stuck bus (SDA held low): bus_error.
  void inject_bus_fault(I2cErrc code, int transfers = kForever);
  void clear_faults();

  I2cResult transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  std::string name() const override { return "fake"; }

  // Counters and log (thread-safe copies).
  std::uint64_t transfers() const;
  std::uint64_t transfers_to(std::uint8_t addr) const;
  std::uint64_t failed_transfers() const;
  std::vector<I2cTransferRecord> log() const;
  void clear_log();
  void set_log_limit(std::size_t n);  // keep the newest n records (default 10000)

 private:
  struct Fault {
    I2cErrc code;
    int left;       // kForever or > 0
    int after = 0;  // transfers still let through first
  };
  std::optional<I2cErrc> take_fault_locked(std::optional<Fault>& f);
  mutable std::mutex mu_;
  std::map<std::uint8_t, I2cDeviceModel*> devices_;
  std::map<std::uint8_t, Fault> addr_faults_;
  std::optional<Fault> bus_fault_;
  std::map<std::uint8_t, std::uint64_t> per_addr_;
  std::uint64_t total_ = 0;
  std::uint64_t failed_ = 0;
  std::vector<I2cTransferRecord> log_;
  std::size_t log_limit_ = 10000;
};

}  // namespace tsswarm::runtime::i2c
