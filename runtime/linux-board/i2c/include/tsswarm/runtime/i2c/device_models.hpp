#pragma once
// Register models of the devices on the e-puck Linux board's I2C bus
// (platform.md). The range-and-bearing model runs the real firmware logic
// (firmware/rab/logic: rab_slave.c state machine, rab_board.c register file,
// rab_rx/rab_tx encoder and decoder), so the drivers are tested against the
// firmware's actual register behaviour.
#include <array>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

#include "tsswarm/runtime/i2c/fake_i2c_bus.hpp"

extern "C" {
#include "rab_board.h"
}

namespace tsswarm::runtime::i2c {

inline constexpr std::uint8_t kGroundSensorAddress = 0x60;
inline constexpr std::uint8_t kRgbLedAddress = 0x61;

// Range-and-bearing board (0x20). Transactions are replayed as the board's
// I2C peripheral would see them: START, address, bytes, repeated START,
// address, reads, STOP, each forwarded to rab_slave_*(). `hardware_ack`:
// like the real dsPIC33F (its I2C module ACKs every received byte in
// hardware), refused bytes are ACKed and only counted by the firmware in
// register 0x3C; false = the logic's NACK is returned as I2cErrc::nack.
class RabBoardModel final : public I2cDeviceModel {
 public:
  explicit RabBoardModel(bool hardware_ack = true);

  I2cResult transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;

  // ---- the air side ----
  // A received message, as the firmware's main loop delivers it to its FIFO
  // (rab_board_deliver; dropped and counted when the FIFO is full).
  void deliver(std::uint32_t data, std::int16_t bearing_e4, std::uint16_t range_raw,
               std::uint16_t peak = 1000, std::uint8_t sensor = 0);
  // Runs `n` 100 us slots: each slot gives the receivers `samples` (peak
  // detector ADC values; nullptr = dark), runs rab_board_slot() and the main
  // loop's rab_board_process(), and decodes what the emitters sent with a
  // second instance of the firmware's receiver (emitter i lit -> its receiver
  // i sees 2000 counts). Returns the emitter mask of the last slot.
  std::uint16_t run_slots(int n, const std::array<std::uint16_t, 12>* samples = nullptr);
  // Frames the emitters sent, decoded by the observer (data, strongest
  // receiver = an emitter that carried it), oldest first; clears them.
  struct Emitted {
    std::uint32_t data;
    std::uint16_t emitters;  // receivers of the observer that decoded it
  };
  std::vector<Emitted> take_emitted();
  // Emitter masks of every slot run since the last call (for air links
  // between two models); clears them.
  std::vector<std::uint16_t> take_slot_masks();

  // ---- inspection (copies under the model's lock) ----
  rab_board_t board() const;
  std::uint8_t data_bits() const;
  std::uint8_t tx_power() const;
  std::uint8_t bad_access() const;
  std::uint8_t fifo_count() const;
  bool tx_busy() const;
  std::uint64_t transactions() const;
  // Power cycle: the board forgets everything (registers back to boot values).
  void reset();

 private:
  mutable std::mutex mu_;
  bool hw_ack_;
  rab_board_t b_{};
  rab_board_t observer_{};
  std::vector<Emitted> emitted_;
  std::vector<std::uint16_t> masks_;
  std::uint64_t transactions_ = 0;
};

// Ground sensor board (0x60): registers 0..5, three big-endian 16-bit values
// (left, centre, right). A write sets the register pointer (extra bytes are
// ignored); a read returns registers from the pointer, incrementing, 0 past 5
// ... (wraps at 6 to 0, like a small register file).
class GroundSensorModel final : public I2cDeviceModel {
 public:
  I2cResult transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  void set_raw(std::array<std::uint16_t, 3> raw);  // left, centre, right
  std::array<std::uint16_t, 3> raw() const;
  std::uint64_t reads() const;

 private:
  mutable std::mutex mu_;
  std::array<std::uint16_t, 3> raw_{};
  std::uint8_t ptr_ = 0;
  std::uint64_t reads_ = 0;
};

// RGB LEDs (0x61): one 9-byte write, no register byte: LED2 R G B, LED1 R G
// B, LED0 R G B. Anything else (other length, a read) is refused: NACK.
class RgbLedModel final : public I2cDeviceModel {
 public:
  I2cResult transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  // Drive values, index = LED number (0, 1, 2), each {r, g, b}.
  std::array<std::array<std::uint8_t, 3>, 3> leds() const;
  std::uint64_t writes() const;
  std::uint64_t refused() const;

 private:
  mutable std::mutex mu_;
  std::array<std::array<std::uint8_t, 3>, 3> leds_{};
  std::uint64_t writes_ = 0;
  std::uint64_t refused_ = 0;
};

}  // namespace tsswarm::runtime::i2c
