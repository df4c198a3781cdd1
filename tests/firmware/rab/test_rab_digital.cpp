// The decoder fed like the e-RandB feeds it: chip masks from the digital
// receiver outputs, peaks from the ADC, and the peak-detector resets it asks for.
#include <gtest/gtest.h>

#include <vector>

#include "rab_test_util.hpp"

namespace {

struct Run {
  std::vector<rab_raw_t> got;
  std::vector<uint16_t> resets;  // per slot
};

// Receiver r sees `chips` (after one idle slot); the peak detectors read
// peak_on while the chip is on and 5 otherwise.
Run feed_mask(rab_rx_t& rx, unsigned r, const std::vector<uint8_t>& chips, uint16_t peak_on) {
  Run out;
  for (std::size_t k = 0; k < chips.size() + 6; ++k) {
    bool on = k >= 1 && k - 1 < chips.size() && chips[k - 1] != 0;
    uint16_t peak[RAB_AIR_RECEIVERS];
    for (auto& p : peak) p = 5;
    if (on) peak[r] = peak_on;
    out.resets.push_back(rab_rx_slot_mask(&rx, static_cast<uint16_t>(on ? 1u << r : 0u), peak));
    rab_raw_t m;
    while (rab_rx_pop(&rx, &m)) out.got.push_back(m);
  }
  return out;
}

}  // namespace

TEST(RabDigital, RoundTripEverySizeWithPeaks) {
  rabtest::Rng rng(11);
  for (uint8_t bits : {8, 16, 24, 32}) {
    for (unsigned r = 0; r < RAB_AIR_RECEIVERS; ++r) {
      rab_rx_t rx;
      rab_rx_init(&rx);
      rab_rx_set_bits(&rx, bits);
      uint32_t data = rng.next();
      auto run = feed_mask(rx, r, rabtest::encode_chips(data, bits, 0), static_cast<uint16_t>(1000 + r));
      ASSERT_EQ(run.got.size(), 1u);
      EXPECT_EQ(run.got[0].data, rab_air_mask(data, bits));
      EXPECT_EQ(run.got[0].mask, 1u << r);
      EXPECT_EQ(run.got[0].peak[r], 1000 + r);  // the sample at the header's last chip
    }
  }
}

TEST(RabDigital, PeakDetectorResetDuringHeaderChips3And4Only) {
  rab_rx_t rx;
  rab_rx_init(&rx);
  auto run = feed_mask(rx, 7, rabtest::encode_chips(0xA5A5, 16, 0), 2000);
  // Slot k = chip k - 1; the reset asked in the slot of chip 3 and of chip 4
  // (counting from 1) holds during the next slot.
  for (std::size_t k = 0; k < run.resets.size(); ++k) {
    uint16_t want = (k == 3 || k == 4) ? (1u << 7) : 0u;
    EXPECT_EQ(run.resets[k], want) << "slot " << k;
  }
  EXPECT_EQ(run.got.size(), 1u);
}

TEST(RabDigital, MaskBitsAboveTheReceiversAreIgnored) {
  rab_rx_t rx;
  rab_rx_init(&rx);
  uint16_t peak[RAB_AIR_RECEIVERS] = {};
  for (int k = 0; k < 20; ++k) EXPECT_EQ(rab_rx_slot_mask(&rx, 0xF000u, peak), 0u);
  EXPECT_EQ(rx.busy, 0u);
}
