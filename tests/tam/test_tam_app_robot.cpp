// The TAM logic's commands, robot link, battery and shutdown
// (firmware/tam-arduino/logic/tam_app.c).
#include "tam_app_fixture.hpp"

namespace tam_test {
namespace {

TEST_F(TamApp, SetLedsReachesTheDriverAndIsAnswered) {
  ready();
  size_t n0 = states().size();
  from_coord({TAM_COORD_SET_LEDS, 10, 20, 30});
  for (uint8_t k = 0; k < TAM_RGB_LEDS; ++k) {
    EXPECT_EQ(tlc_model_output(&f.tlc, uint8_t(3 * k)), 10);
    EXPECT_EQ(tlc_model_output(&f.tlc, uint8_t(3 * k + 1)), 20);
    EXPECT_EQ(tlc_model_output(&f.tlc, uint8_t(3 * k + 2)), 30);
  }
  auto s = states();
  ASSERT_EQ(s.size(), n0 + 1);
  EXPECT_EQ(s.back().r, 10);
  EXPECT_EQ(s.back().b, 30);
  EXPECT_EQ(s.back().flags & TAM_STATE_FLAG_BOOT, 0);
  // the same colour again is answered again
  from_coord({TAM_COORD_SET_LEDS, 10, 20, 30});
  advance(TAM_REPORT_MIN_GAP_MS);
  EXPECT_EQ(states().size(), n0 + 2);
}

TEST_F(TamApp, LedDriverFailureIsCountedAndRetried) {
  f.i2c_ok = false;
  ready();
  EXPECT_GE(app.counters[TAM_DIAG_C_I2C_FAILED], 1u);
  from_coord({TAM_COORD_SET_LEDS, 1, 2, 3});
  uint16_t failed = app.counters[TAM_DIAG_C_I2C_FAILED];
  EXPECT_GE(failed, 2u);
  f.i2c_ok = true;
  from_coord({TAM_COORD_SET_LEDS, 1, 2, 3});
  EXPECT_EQ(app.counters[TAM_DIAG_C_I2C_FAILED], failed);
  EXPECT_EQ(tlc_model_output(&f.tlc, 0), 1);  // re-initialised, then coloured
}

TEST_F(TamApp, WriteRobotIsRepeatedWhileTheRobotIsInside) {
  ready();
  from_coord({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_HELLO});
  advance(500);
  EXPECT_TRUE(f.ir_sent.empty()) << "nobody inside";
  robot_enters();
  advance(500);
  EXPECT_TRUE(f.ir_sent.empty()) << "a byte written while nobody was inside is dropped";
  from_coord({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_HELLO});
  ASSERT_EQ(f.ir_sent.size(), 1u) << "a new byte goes out at once";
  f.ir_sent.clear();
  advance(1000);
  EXPECT_GE(f.ir_sent.size(), 4u);
  EXPECT_LE(f.ir_sent.size(), 6u);
  for (uint8_t b : f.ir_sent) EXPECT_EQ(b, TAM_ROBOT_HELLO);
  EXPECT_NE(states().back().flags & TAM_STATE_FLAG_IR_SENDING, 0);
  // a busy encoder is not interrupted
  f.busy = true;
  f.ir_sent.clear();
  advance(600);
  EXPECT_TRUE(f.ir_sent.empty());
  f.busy = false;
  // a new byte goes out at once
  from_coord({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_WORKING});
  ASSERT_EQ(f.ir_sent.size(), 1u);
  EXPECT_EQ(f.ir_sent[0], TAM_ROBOT_WORKING);
  // silence
  from_coord({TAM_COORD_WRITE_ROBOT, 0, TAM_WRITE_FLAG_SILENCE});
  f.ir_sent.clear();
  advance(1000);
  EXPECT_TRUE(f.ir_sent.empty());
  advance(TAM_REPORT_MIN_GAP_MS);
  EXPECT_EQ(states().back().flags & TAM_STATE_FLAG_IR_SENDING, 0);
}

TEST_F(TamApp, ARobotLeavingMidDialogueIsCountedAndSilencesTheTam) {
  ready();
  robot_enters();
  from_coord({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_WORKING});
  robot_leaves();
  EXPECT_EQ(app.counters[TAM_DIAG_C_ROBOT_LEFT], 1u);
  f.ir_sent.clear();
  robot_enters();  // the next robot does not get the old byte
  advance(1000);
  EXPECT_TRUE(f.ir_sent.empty());
  // leaving after the final answer is not counted
  from_coord({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_RIGHT});
  robot_leaves();
  EXPECT_EQ(app.counters[TAM_DIAG_C_ROBOT_LEFT], 1u);
}

TEST_F(TamApp, RobotBytesAreReportedWithACount) {
  ready();
  robot_enters();
  // the robot's word, as the receiver's capture edges
  ircom_enc_t e;
  ircom_enc_init(&e);
  ircom_enc_push(&e, 0x2A);
  uint8_t prev = 0;
  uint32_t t = 10000;  // after > IRCOM_QUIET_TICKS of darkness
  while (ircom_enc_busy(&e)) {
    uint8_t lv = ircom_enc_tick(&e);
    if (lv != prev) tam_app_ir_edge(&app, t, lv);
    prev = lv;
    t += TAM_ICP_COUNTS_PER_SAMPLE;
  }
  tam_app_ir_advance(&app, t + 10000);
  advance(TAM_REPORT_MIN_GAP_MS + 10);
  auto s = states();
  EXPECT_EQ(s.back().robot_byte, 0x2A);
  EXPECT_EQ(s.back().robot_count, 1);
  // while our own word goes out, the receiver is ignored
  f.busy = true;
  ircom_enc_push(&e, 0x55);
  while (ircom_enc_busy(&e)) {
    uint8_t lv = ircom_enc_tick(&e);
    if (lv != prev) tam_app_ir_edge(&app, t, lv);
    prev = lv;
    t += TAM_ICP_COUNTS_PER_SAMPLE;
  }
  tam_app_ir_advance(&app, t + 10000);
  EXPECT_EQ(app.robot_count, 1);
}

TEST_F(TamApp, ShutdownSendsAFinalStateAndPowersOff) {
  ready();
  from_coord({TAM_COORD_SET_LEDS, 50, 50, 50});
  size_t n0 = states().size();
  from_coord({TAM_COORD_SHUTDOWN});
  EXPECT_EQ(states().size(), n0 + 1);
  EXPECT_EQ(f.power_off, 0);
  advance(TAM_SHUTDOWN_DELAY_MS + 20);
  EXPECT_EQ(f.power_off, 1);
  EXPECT_EQ(app.phase, TAM_PHASE_OFF);
  EXPECT_EQ(tlc_model_output(&f.tlc, 0), 0);
  EXPECT_NE(f.tlc.regs[TLC59116_REG_MODE1] & TLC59116_MODE1_OSC_OFF, 0);
  // further commands are ignored
  from_coord({TAM_COORD_SET_LEDS, 1, 1, 1});
  EXPECT_EQ(f.tlc.regs[TLC59116_REG_PWM0], 50);
}

TEST_F(TamApp, BatteryWarnsThenPowersOff) {
  ready();
  tam_app_battery(&app, 3450, now);
  advance(TAM_REPORT_MIN_GAP_MS + 10);
  EXPECT_NE(states().back().flags & TAM_STATE_FLAG_BATTERY_LOW, 0);
  EXPECT_EQ(states().back().battery_mv, 3450);
  tam_app_battery(&app, 3550, now);  // hysteresis: still low
  EXPECT_TRUE(app.battery_low);
  tam_app_battery(&app, 3650, now);
  EXPECT_FALSE(app.battery_low);
  // implausible readings never power off
  for (int i = 0; i < 20; ++i) tam_app_battery(&app, 100, now);
  advance(TAM_SHUTDOWN_DELAY_MS + 20);
  EXPECT_EQ(f.power_off, 0);
  for (unsigned i = 0; i + 1 < TAM_BATTERY_OFF_SAMPLES; ++i) tam_app_battery(&app, 3200, now);
  tam_app_battery(&app, 3400, now);  // one good sample restarts the count
  for (unsigned i = 0; i + 1 < TAM_BATTERY_OFF_SAMPLES; ++i) tam_app_battery(&app, 3200, now);
  advance(TAM_SHUTDOWN_DELAY_MS + 20);
  EXPECT_EQ(f.power_off, 0);
  tam_app_battery(&app, 3200, now);
  advance(TAM_SHUTDOWN_DELAY_MS + 20);
  EXPECT_EQ(f.power_off, 1);
}

}  // namespace
}  // namespace tam_test
