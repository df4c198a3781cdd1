// TLC59116 command sequences (firmware/tam-arduino/logic/tlc59116.c) applied
// to the register model the simavr harness uses too.
#include <gtest/gtest.h>

#include "tam/tlc59116.h"
#include "tlc59116_model.h"

namespace {

void apply(tlc_model_t& m, const uint8_t* bytes, uint8_t n) {
  tlc_model_start(&m);
  for (uint8_t i = 0; i < n; ++i) tlc_model_write(&m, bytes[i]);
}

TEST(TamTlc59116, InitWakesTheOscillatorAndSetsPwmMode) {
  tlc_model_t m;
  tlc_model_init(&m);
  uint8_t buf[TLC59116_MAX_WRITE];
  uint8_t n = tlc59116_build_init(buf);
  EXPECT_EQ(n, 25u);
  EXPECT_EQ(buf[0], 0x80u);  // auto-increment all, from MODE1
  apply(m, buf, n);
  EXPECT_EQ(m.regs[TLC59116_REG_MODE1] & TLC59116_MODE1_OSC_OFF, 0);
  EXPECT_EQ(m.regs[TLC59116_REG_MODE2], 0x00);
  EXPECT_EQ(m.regs[TLC59116_REG_LEDOUT0], 0xAA);
  EXPECT_EQ(m.regs[TLC59116_REG_LEDOUT0 + 2], 0xAA);
  EXPECT_EQ(m.regs[TLC59116_REG_LEDOUT0 + 3], 0x00);
  EXPECT_EQ(m.regs[TLC59116_REG_GRPPWM], 0xFF);
  for (uint8_t ch = 0; ch < 16; ++ch) EXPECT_EQ(tlc_model_output(&m, ch), 0) << int(ch);
}

TEST(TamTlc59116, ColourReachesEveryRgbLed) {
  tlc_model_t m;
  tlc_model_init(&m);
  uint8_t buf[TLC59116_MAX_WRITE];
  apply(m, buf, tlc59116_build_init(buf));
  uint8_t n = tlc59116_build_color(buf, 200, 10, 0x7E);
  EXPECT_EQ(n, 17u);
  EXPECT_EQ(buf[0], 0x82u);
  apply(m, buf, n);
  for (uint8_t k = 0; k < TAM_RGB_LEDS; ++k) {
    EXPECT_EQ(tlc_model_output(&m, uint8_t(3 * k)), 200);
    EXPECT_EQ(tlc_model_output(&m, uint8_t(3 * k + 1)), 10);
    EXPECT_EQ(tlc_model_output(&m, uint8_t(3 * k + 2)), 0x7E);
  }
  for (uint8_t ch = 12; ch < 16; ++ch) EXPECT_EQ(tlc_model_output(&m, ch), 0);
}

TEST(TamTlc59116, WithoutInitTheDriverStaysDark) {
  tlc_model_t m;
  tlc_model_init(&m);  // reset state: oscillator off, outputs off
  uint8_t buf[TLC59116_MAX_WRITE];
  apply(m, buf, tlc59116_build_color(buf, 255, 255, 255));
  EXPECT_EQ(m.regs[TLC59116_REG_PWM0], 255);
  EXPECT_EQ(tlc_model_output(&m, 0), 0);
}

TEST(TamTlc59116, OffAndSleep) {
  tlc_model_t m;
  tlc_model_init(&m);
  uint8_t buf[TLC59116_MAX_WRITE];
  apply(m, buf, tlc59116_build_init(buf));
  apply(m, buf, tlc59116_build_color(buf, 1, 2, 3));
  apply(m, buf, tlc59116_build_outputs_off(buf));
  for (uint8_t i = 0; i < 4; ++i) EXPECT_EQ(m.regs[TLC59116_REG_LEDOUT0 + i], 0);
  EXPECT_EQ(tlc_model_output(&m, 0), 0);
  uint8_t n = tlc59116_build_sleep(buf);
  EXPECT_EQ(n, 2u);
  apply(m, buf, n);
  EXPECT_NE(m.regs[TLC59116_REG_MODE1] & TLC59116_MODE1_OSC_OFF, 0);
}

}  // namespace
