// The Si3000 codec's control frames: word format and the speaker's register
// set-up sequence, word by word, against golden values.
#include <gtest/gtest.h>

#include <vector>

extern "C" {
#include "pic/si3000.h"
}

namespace {

std::vector<uint16_t> run(si3000_setup_t& s) {
  std::vector<uint16_t> out;
  uint16_t primary = 0, secondary = 0;
  while (si3000_setup_next(&s, &primary, &secondary)) {
    EXPECT_EQ(primary, 0x0001u) << "every control word needs the request bit in the primary word";
    out.push_back(secondary);
  }
  return out;
}

}  // namespace

TEST(Si3000, WordFormat) {
  EXPECT_EQ(si3000_write_word(SI3000_REG_CONTROL1, 0x18), 0x0118u);  // the data sheet's example
  EXPECT_EQ(si3000_write_word(SI3000_REG_DAC_VOLUME, 0x5F), 0x075Fu);
  EXPECT_EQ(si3000_write_word(31, 0xFF), 0x1FFFu);  // bit 13 (read) stays 0
  EXPECT_EQ(si3000_read_word(SI3000_REG_STATUS), 0x2800u);
  EXPECT_EQ(si3000_read_word(1), 0x2100u);
  EXPECT_EQ(si3000_write_word(32, 0), 0xFFFFu);  // 5-bit address only
  EXPECT_EQ(si3000_read_word(40), 0xFFFFu);
}

TEST(Si3000, DefaultSetupSequenceIsTheEpuckOne) {
  si3000_config_t cfg;
  si3000_default_config(&cfg);
  si3000_setup_t s;
  ASSERT_TRUE(si3000_setup_init(&s, &cfg));
  const std::vector<uint16_t> golden = {
      0x0300,  // PLL1 divide N1 = 0
      0x0413,  // PLL1 multiply M1 = 0x13
      0x0118,  // Control 1: speaker and line drivers on, chip and mic bias on
      0x0200,  // Control 2: high-pass on, no loopback
      0x0602,  // ADC volume: line out on
      0x075F,  // DAC volume: TX PGA 0 dB (23), both speakers on
      0x0900,  // analog attenuation: none
  };
  EXPECT_EQ(run(s), golden);
  uint16_t p = 7, q = 7;
  EXPECT_FALSE(si3000_setup_next(&s, &p, &q));  // done: nothing written
  EXPECT_EQ(p, 7u);
  EXPECT_EQ(q, 7u);
}

TEST(Si3000, VolumeAndMute) {
  EXPECT_EQ(si3000_dac_volume(SI3000_TX_PGA_0DB, false), 0x5Fu);
  EXPECT_EQ(si3000_dac_volume(SI3000_TX_PGA_0DB, true), 0x5Cu);  // both speaker bits 0 = muted
  EXPECT_EQ(si3000_dac_volume(31, false), 0x7Fu);
  EXPECT_EQ(si3000_dac_volume(0, false), 0x03u);
  EXPECT_EQ(si3000_dac_volume(200, false), 0x7Fu);  // clamped
  uint16_t w[2] = {0, 0};
  ASSERT_TRUE(si3000_volume_words(10, 2, false, w));
  EXPECT_EQ(w[0], 0x072Bu);  // 10 << 2 | 0x03
  EXPECT_EQ(w[1], 0x0902u);
  EXPECT_FALSE(si3000_volume_words(32, 0, false, w));
  EXPECT_FALSE(si3000_volume_words(0, 4, false, w));
}

TEST(Si3000, OutOfRangeConfigGivesAnEmptySequence) {
  si3000_config_t cfg;
  si3000_default_config(&cfg);
  cfg.speaker_att = 4;
  si3000_setup_t s;
  EXPECT_FALSE(si3000_setup_init(&s, &cfg));
  uint16_t p = 0, q = 0;
  EXPECT_FALSE(si3000_setup_next(&s, &p, &q));
  si3000_default_config(&cfg);
  cfg.muted = true;
  cfg.tx_gain = 12;
  ASSERT_TRUE(si3000_setup_init(&s, &cfg));
  auto words = run(s);
  ASSERT_EQ(words.size(), SI3000_SETUP_WORDS);
  EXPECT_EQ(words[5], 0x0730u);  // 12 << 2, muted
}
