// Register models of the Linux board's I2C devices (device_models.hpp).
#include "tsswarm/runtime/i2c/device_models.hpp"

namespace tsswarm::runtime::i2c {

// ---------------- range and bearing: the real firmware logic ----------------

RabBoardModel::RabBoardModel(bool hardware_ack) : hw_ack_(hardware_ack) {
  rab_board_init(&b_);
  rab_board_init(&observer_);
}

void RabBoardModel::reset() {
  std::lock_guard lock(mu_);
  rab_board_init(&b_);
  rab_board_init(&observer_);
  emitted_.clear();
  masks_.clear();
}

I2cResult RabBoardModel::transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  std::lock_guard lock(mu_);
  ++transactions_;
  rab_slave_start(&b_);
  if (!tx.empty()) {
    if (!rab_slave_address(&b_, RAB_I2C_ADDR_WRITE)) {
      rab_slave_stop(&b_);
      return I2cResult::failure(I2cErrc::nack, "rab: address refused", 6);
    }
    for (std::size_t i = 0; i < tx.size(); ++i) {
      const bool ack = rab_slave_write(&b_, tx[i]);
      if (!ack && !hw_ack_) {
        rab_slave_stop(&b_);
        return I2cResult::failure(I2cErrc::nack, "rab: byte " + std::to_string(i) + " refused by the firmware", 121);
      }
    }
  }
  if (!rx.empty()) {
    rab_slave_start(&b_);  // (repeated) START
    if (!rab_slave_address(&b_, RAB_I2C_ADDR_READ)) {
      rab_slave_stop(&b_);
      return I2cResult::failure(I2cErrc::nack, "rab: address refused", 6);
    }
    for (auto& v : rx) v = rab_slave_read(&b_);
  }
  rab_slave_stop(&b_);
  return {};
}

void RabBoardModel::deliver(std::uint32_t data, std::int16_t bearing_e4, std::uint16_t range_raw, std::uint16_t peak,
                            std::uint8_t sensor) {
  std::lock_guard lock(mu_);
  rab_msg_t m{};
  m.data = data;
  m.g.bearing_e4 = bearing_e4;
  m.g.range = range_raw;
  m.g.peak = peak;
  m.g.sensor = sensor;
  rab_board_deliver(&b_, &m);
}

std::uint16_t RabBoardModel::run_slots(int n, const std::array<std::uint16_t, 12>* samples) {
  std::lock_guard lock(mu_);
  static const std::array<std::uint16_t, 12> dark{};
  const std::array<std::uint16_t, 12>& s = samples != nullptr ? *samples : dark;
  std::uint16_t mask = 0;
  for (int k = 0; k < n; ++k) {
    mask = rab_board_slot(&b_, s.data());
    while (rab_board_process(&b_)) {
    }
    if (observer_.data_bits != b_.data_bits) {
      observer_.data_bits = b_.data_bits;
      rab_rx_set_bits(&observer_.rx, b_.data_bits);
    }
    std::uint16_t obs[RAB_AIR_RECEIVERS];
    for (unsigned i = 0; i < RAB_AIR_RECEIVERS; ++i) obs[i] = ((mask >> i) & 1u) != 0 ? 2000 : 0;
    (void)rab_board_slot(&observer_, obs);
    rab_raw_t raw;
    while (rab_board_take(&observer_, &raw)) {
      if (emitted_.size() < 100000) emitted_.push_back({raw.data, raw.mask});
    }
    if (masks_.size() >= 400000) masks_.clear();  // nobody collects them (model server)
    masks_.push_back(mask);
  }
  return mask;
}

std::vector<RabBoardModel::Emitted> RabBoardModel::take_emitted() {
  std::lock_guard lock(mu_);
  std::vector<Emitted> out;
  out.swap(emitted_);
  return out;
}

std::vector<std::uint16_t> RabBoardModel::take_slot_masks() {
  std::lock_guard lock(mu_);
  std::vector<std::uint16_t> out;
  out.swap(masks_);
  return out;
}

rab_board_t RabBoardModel::board() const {
  std::lock_guard lock(mu_);
  return b_;
}
std::uint8_t RabBoardModel::data_bits() const {
  std::lock_guard lock(mu_);
  return b_.data_bits;
}
std::uint8_t RabBoardModel::tx_power() const {
  std::lock_guard lock(mu_);
  return b_.tx_power;
}
std::uint8_t RabBoardModel::bad_access() const {
  std::lock_guard lock(mu_);
  return b_.bad_access;
}
std::uint8_t RabBoardModel::fifo_count() const {
  std::lock_guard lock(mu_);
  return b_.fifo.count;
}
bool RabBoardModel::tx_busy() const {
  std::lock_guard lock(mu_);
  return rab_tx_busy(&b_.tx);
}
std::uint64_t RabBoardModel::transactions() const {
  std::lock_guard lock(mu_);
  return transactions_;
}

// ---------------- ground sensor (0x60) ----------------

I2cResult GroundSensorModel::transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  std::lock_guard lock(mu_);
  if (!tx.empty()) {
    if (tx[0] > 5) return I2cResult::failure(I2cErrc::nack, "ground: no register " + std::to_string(tx[0]), 121);
    ptr_ = tx[0];
  }
  if (!rx.empty()) {
    ++reads_;
    for (auto& v : rx) {
      const std::uint16_t w = raw_[ptr_ / 2];
      v = (ptr_ % 2 == 0) ? static_cast<std::uint8_t>(w >> 8) : static_cast<std::uint8_t>(w & 0xFF);
      ptr_ = static_cast<std::uint8_t>((ptr_ + 1) % 6);
    }
  }
  return {};
}

void GroundSensorModel::set_raw(std::array<std::uint16_t, 3> raw) {
  std::lock_guard lock(mu_);
  raw_ = raw;
}
std::array<std::uint16_t, 3> GroundSensorModel::raw() const {
  std::lock_guard lock(mu_);
  return raw_;
}
std::uint64_t GroundSensorModel::reads() const {
  std::lock_guard lock(mu_);
  return reads_;
}

// ---------------- RGB LEDs (0x61) ----------------

I2cResult RgbLedModel::transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  std::lock_guard lock(mu_);
  if (tx.size() != 9 || !rx.empty()) {
    ++refused_;
    return I2cResult::failure(I2cErrc::nack, "rgb leds: only a 9-byte write is accepted", 121);
  }
  for (int led = 0; led < 3; ++led)
    for (int c = 0; c < 3; ++c)
      leds_[static_cast<std::size_t>(2 - led)][static_cast<std::size_t>(c)] = tx[static_cast<std::size_t>(led * 3 + c)];
  ++writes_;
  return {};
}

std::array<std::array<std::uint8_t, 3>, 3> RgbLedModel::leds() const {
  std::lock_guard lock(mu_);
  return leds_;
}
std::uint64_t RgbLedModel::writes() const {
  std::lock_guard lock(mu_);
  return writes_;
}
std::uint64_t RgbLedModel::refused() const {
  std::lock_guard lock(mu_);
  return refused_;
}

}  // namespace tsswarm::runtime::i2c
