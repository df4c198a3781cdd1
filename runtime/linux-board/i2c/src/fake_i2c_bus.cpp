// The fake bus (fake_i2c_bus.hpp).
#include "tsswarm/runtime/i2c/fake_i2c_bus.hpp"

#include <cstdio>

namespace tsswarm::runtime::i2c {
namespace {
std::string addr_text(std::uint8_t a) {
  char b[24];
  std::snprintf(b, sizeof b, "fake addr 0x%02x", static_cast<unsigned>(a));
  return b;
}
}  // namespace

void FakeI2cBus::attach(std::uint8_t addr, I2cDeviceModel& model) {
  std::lock_guard lock(mu_);
  devices_[addr] = &model;
}

void FakeI2cBus::detach(std::uint8_t addr) {
  std::lock_guard lock(mu_);
  devices_.erase(addr);
}

void FakeI2cBus::inject_fault(std::uint8_t addr, I2cErrc code, int transfers, int after) {
  std::lock_guard lock(mu_);
  if (transfers == 0) {
    addr_faults_.erase(addr);
    return;
  }
  addr_faults_[addr] = Fault{code, transfers, after};
}

void FakeI2cBus::inject_bus_fault(I2cErrc code, int transfers) {
  std::lock_guard lock(mu_);
  if (transfers == 0) {
    bus_fault_.reset();
    return;
  }
  bus_fault_ = Fault{code, transfers, 0};
}

void FakeI2cBus::clear_faults() {
  std::lock_guard lock(mu_);
  addr_faults_.clear();
  bus_fault_.reset();
}

std::optional<I2cErrc> FakeI2cBus::take_fault_locked(std::optional<Fault>& f) {
  if (!f) return std::nullopt;
  if (f->after > 0) {
    --f->after;
    return std::nullopt;
  }
  const I2cErrc c = f->code;
  if (f->left != kForever && --f->left <= 0) f.reset();
  return c;
}

I2cResult FakeI2cBus::transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (I2cResult r = i2c_check_args(addr, tx.size(), rx.size()); !r) return r;
  std::lock_guard lock(mu_);
  ++total_;
  ++per_addr_[addr];
  I2cResult r;
  std::optional<I2cErrc> fault = take_fault_locked(bus_fault_);
  if (!fault) {
    auto it = addr_faults_.find(addr);
    if (it != addr_faults_.end()) {
      std::optional<Fault> f = it->second;
      fault = take_fault_locked(f);
      if (f) it->second = *f;
      else addr_faults_.erase(it);
    }
  }
  if (fault) {
    switch (*fault) {
      case I2cErrc::nack: r = I2cResult::failure(*fault, addr_text(addr) + ": injected NACK", 121); break;
      case I2cErrc::timeout: r = I2cResult::failure(*fault, addr_text(addr) + ": injected timeout", 110); break;
      case I2cErrc::bus_error: r = I2cResult::failure(*fault, addr_text(addr) + ": injected stuck bus", 5); break;
      default: r = I2cResult::failure(*fault, addr_text(addr) + ": injected fault"); break;
    }
  } else {
    auto dev = devices_.find(addr);
    if (dev == devices_.end()) {
      r = I2cResult::failure(I2cErrc::nack, addr_text(addr) + ": no device (address NACK)", 6);
    } else {
      r = dev->second->transfer(tx, rx);
      if (!r && r.detail.empty()) r.detail = addr_text(addr);
      else if (!r) r.detail = addr_text(addr) + ": " + r.detail;
    }
  }
  if (!r) ++failed_;
  if (log_limit_ > 0) {
    if (log_.size() >= log_limit_) log_.erase(log_.begin(), log_.begin() + static_cast<std::ptrdiff_t>(log_limit_ / 2));
    I2cTransferRecord rec;
    rec.addr = addr;
    rec.tx.assign(tx.begin(), tx.end());
    if (r) rec.rx.assign(rx.begin(), rx.end());
    rec.result = r.code;
    log_.push_back(std::move(rec));
  }
  return r;
}

std::uint64_t FakeI2cBus::transfers() const {
  std::lock_guard lock(mu_);
  return total_;
}

std::uint64_t FakeI2cBus::transfers_to(std::uint8_t addr) const {
  std::lock_guard lock(mu_);
  auto it = per_addr_.find(addr);
  return it == per_addr_.end() ? 0 : it->second;
}

std::uint64_t FakeI2cBus::failed_transfers() const {
  std::lock_guard lock(mu_);
  return failed_;
}

std::vector<I2cTransferRecord> FakeI2cBus::log() const {
  std::lock_guard lock(mu_);
  return log_;
}

void FakeI2cBus::clear_log() {
  std::lock_guard lock(mu_);
  log_.clear();
}

void FakeI2cBus::set_log_limit(std::size_t n) {
  std::lock_guard lock(mu_);
  log_limit_ = n;
  if (log_.size() > n) log_.erase(log_.begin(), log_.end() - static_cast<std::ptrdiff_t>(n));
}

}  // namespace tsswarm::runtime::i2c
