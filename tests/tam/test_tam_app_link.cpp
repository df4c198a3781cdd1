// The TAM logic's XBee side (firmware/tam-arduino/logic/tam_xbee.c): boot,
// discovery, reports, transmit status, faults on the link.
#include "tam_app_fixture.hpp"

namespace tam_test {
namespace {

TEST_F(TamApp, BootResetsTheXbeeSetsTheNetworkAndFindsTheCoordinator) {
  boot(2);
  ASSERT_EQ(f.reset_calls.size(), 1u);
  EXPECT_TRUE(f.reset_calls[0]);
  advance(TAM_XBEE_RESET_MS + 10);
  ASSERT_EQ(f.reset_calls.size(), 2u);
  EXPECT_FALSE(f.reset_calls[1]);
  EXPECT_TRUE(f.frames.empty());
  feed_wire(Bytes(TAM_GOLDEN_MODEM_RESET_WIRE, TAM_GOLDEN_MODEM_RESET_WIRE + sizeof TAM_GOLDEN_MODEM_RESET_WIRE));
  tam_app_step(&app, now);
  // the ID command is the golden one (frame ID 1, network 0x2A10 + 2)
  ASSERT_EQ(f.frames.size(), 1u);
  EXPECT_EQ(f.frames[0], Bytes(TAM_GOLDEN_AT_ID_FD, TAM_GOLDEN_AT_ID_FD + sizeof TAM_GOLDEN_AT_ID_FD));
  answer_at(XB_AT_STATUS_OK);
  ASSERT_EQ(f.frames.size(), 2u);
  EXPECT_EQ(f.frames[1], Bytes(TAM_GOLDEN_AT_DN_FD, TAM_GOLDEN_AT_DN_FD + sizeof TAM_GOLDEN_AT_DN_FD));
  answer_at(XB_AT_STATUS_OK, dn_answer());
  advance(TAM_REPORT_MIN_GAP_MS);
  EXPECT_EQ(app.phase, TAM_PHASE_READY);
  auto s = states();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].flags & TAM_STATE_FLAG_BOOT, TAM_STATE_FLAG_BOOT);
  EXPECT_EQ(s[0].present, 0);
  // the LED driver was initialised at boot, dark
  EXPECT_EQ(f.tlc.regs[TLC59116_REG_LEDOUT0], 0xAA);
  EXPECT_EQ(tlc_model_output(&f.tlc, 0), 0);
}

TEST_F(TamApp, WithoutModemStatusTheBootGoesOnAfterATimeout) {
  boot(0);
  advance(TAM_XBEE_RESET_MS + TAM_XBEE_MODEM_WAIT_MS - 100);
  EXPECT_TRUE(f.frames.empty());
  advance(200);
  xb_at_command_t c;
  ASSERT_TRUE(last_at(&c));
  EXPECT_EQ(std::string(c.cmd, 2), "ID");
  EXPECT_EQ(c.param[1], 0x10);  // network 0
  // an ID that never gets an answer is retried, then the radio's own network is kept
  advance(TAM_AT_TIMEOUT_MS * TAM_AT_RETRIES + 50);
  ASSERT_TRUE(last_at(&c));
  EXPECT_EQ(std::string(c.cmd, 2), "DN");
  int ids = 0;
  for (auto& fr : f.frames) ids += fr[0] == XB_T_AT_COMMAND && fr[2] == 'I';
  EXPECT_EQ(ids, static_cast<int>(TAM_AT_RETRIES));
}

TEST_F(TamApp, NoCoordinatorMeansBackOffAndTheTamKeepsWorking) {
  boot();
  advance(30);
  feed(Bytes(TAM_GOLDEN_MODEM_RESET_FD, TAM_GOLDEN_MODEM_RESET_FD + 2));
  tam_app_step(&app, now);
  answer_at(XB_AT_STATUS_OK);
  std::vector<uint32_t> dn_times;
  auto count_dn = [&] {
    int n = 0;
    for (auto& fr : f.frames) n += fr[0] == XB_T_AT_COMMAND && fr[2] == 'D' && fr[3] == 'N';
    return n;
  };
  for (int attempt = 0; attempt < 4; ++attempt) {
    ASSERT_EQ(count_dn(), attempt + 1);
    answer_at(XB_AT_STATUS_ERROR);
    EXPECT_EQ(app.phase, TAM_PHASE_BACKOFF);
    uint32_t wait = TAM_DISCOVERY_BACKOFF_MIN_MS << attempt;
    advance(wait - 20);
    EXPECT_EQ(count_dn(), attempt + 1) << "too early, attempt " << attempt;
    advance(40);
  }
  EXPECT_EQ(app.counters[TAM_DIAG_C_DISCOVERY], 4u);
  // no state can be sent, but sensing goes on
  robot_enters();
  EXPECT_TRUE(app.presence.present);
  EXPECT_TRUE(states().empty());
  // a DN that times out counts as a failure too
  advance(TAM_DN_TIMEOUT_MS + 10);
  EXPECT_EQ(app.counters[TAM_DIAG_C_DISCOVERY], 5u);
  // the back-off is capped
  for (int i = 0; i < 10; ++i) {
    advance(TAM_DISCOVERY_BACKOFF_MAX_MS + 10, 50);
    answer_at(XB_AT_STATUS_ERROR);
  }
  EXPECT_EQ(app.backoff_ms, TAM_DISCOVERY_BACKOFF_MAX_MS);
  // found at last: the first report already says a robot is inside
  advance(TAM_DISCOVERY_BACKOFF_MAX_MS + 10, 50);
  answer_at(XB_AT_STATUS_OK, dn_answer());
  advance(100);
  auto s = states();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].present, 1);
}

TEST_F(TamApp, ReportsEveryTenSecondsAndOnChange) {
  ready();
  size_t n0 = states().size();
  advance(TAM_REPORT_PERIOD_MS - 200, 50);
  EXPECT_EQ(states().size(), n0);
  advance(300, 50);
  EXPECT_EQ(states().size(), n0 + 1);
  robot_enters();
  auto s = states();
  ASSERT_EQ(s.size(), n0 + 2);
  EXPECT_EQ(s.back().present, 1);
  // battery changes alone are not a change
  tam_app_battery(&app, 3900, now);
  advance(200);
  EXPECT_EQ(states().size(), n0 + 2);
}

TEST_F(TamApp, GarbledFramesAndUnknownMessagesAreCountedAndReported) {
  ready();
  feed_wire({0x7E, 0x00, 0x05, 0x90, 0x01});  // truncated by the next frame
  feed_wire({0x7E, 0x00, 0x02, 0x8A, 0x00, 0x00});  // bad checksum
  feed_wire({0x7E, 0x7F, 0xFF});                    // oversize
  feed_wire({0x7E, 0x00, 0x02, 0x7D, 0x01});        // bad escape
  feed({0x95, 0x01});                                // unknown frame type
  from_coord({11});                                  // unknown message type
  from_coord({TAM_COORD_SET_LEDS, 1, 2});            // bad length
  from_coord({TAM_COORD_WRITE_ROBOT, 1, 0x80});      // bad flags
  feed({XB_T_TX_STATUS, 1, 2});                      // malformed transmit status
  from_coord({TAM_COORD_GET_DIAG});
  auto d = diags();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_XB_TRUNCATED], 1u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_XB_BAD_CHECKSUM], 1u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_XB_OVERSIZE], 1u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_XB_BAD_ESCAPE], 1u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_UNKNOWN_TYPE], 2u);
  EXPECT_EQ(d[0].counters[TAM_DIAG_C_BAD_MESSAGE], 3u);
  EXPECT_EQ(d[0].version, TAM_FW_VERSION);
  EXPECT_EQ(d[0].reset_cause, 0x01);
  // the TAM still works: SET_LEDS is applied
  from_coord({TAM_COORD_SET_LEDS, 9, 9, 9});
  EXPECT_EQ(tlc_model_output(&f.tlc, 0), 9);
  // changed counters go out after the next periodic report too
  f.frames.clear();
  feed_wire({0x7E, 0x00, 0x02, 0x8A, 0x00, 0x00});
  advance(TAM_REPORT_PERIOD_MS + 100, 50);
  EXPECT_EQ(diags().size(), 1u);
}

TEST_F(TamApp, FailedTransmissionsLeadToRediscovery) {
  ready();
  for (unsigned i = 0; i < TAM_TX_FAILS_TO_REDISCOVER; ++i) {
    from_coord({TAM_COORD_GET_DIAG});
    advance(TAM_TX_STATUS_TIMEOUT_MS + 10, 50);  // no transmit status: a failure
  }
  EXPECT_EQ(app.counters[TAM_DIAG_C_TX_FAILED], TAM_TX_FAILS_TO_REDISCOVER);
  EXPECT_FALSE(app.have_coord);
  advance(TAM_DISCOVERY_BACKOFF_MIN_MS + 20);
  xb_at_command_t c;
  ASSERT_TRUE(last_at(&c));
  EXPECT_EQ(std::string(c.cmd, 2), "DN");
  EXPECT_EQ(app.phase, TAM_PHASE_DISCOVER);
}

TEST_F(TamApp, DeliveredFramesKeepTheCoordinator) {
  ready();
  for (int i = 0; i < 5; ++i) {
    from_coord({TAM_COORD_SET_LEDS, uint8_t(i), 0, 0});
    ack_all();
    advance(100);
  }
  EXPECT_EQ(app.counters[TAM_DIAG_C_TX_FAILED], 0u);
  EXPECT_EQ(app.phase, TAM_PHASE_READY);
  // a NO_ACK status is a failure
  from_coord({TAM_COORD_GET_DIAG});
  xb_tx_request_t t;
  ASSERT_TRUE(xb_parse_tx_request(f.frames.back().data(), static_cast<uint16_t>(f.frames.back().size()), &t));
  uint8_t fd[8];
  feed(Bytes(fd, fd + xb_build_tx_status(fd, sizeof fd, t.frame_id, 2, XB_DELIVERY_NO_ACK, 0)));
  EXPECT_EQ(app.counters[TAM_DIAG_C_TX_FAILED], 1u);
}

TEST_F(TamApp, ACommandFromANewCoordinatorIsAdopted) {
  ready();
  const xb_addr64_t other = xb_addr64_from_u64(0x0013A20011223344ull);
  from_coord({TAM_COORD_SET_LEDS, 5, 5, 5}, &other);
  EXPECT_TRUE(xb_addr64_equal(&app.coord, &other));
  xb_tx_request_t t;
  ASSERT_TRUE(xb_parse_tx_request(f.frames.back().data(), static_cast<uint16_t>(f.frames.back().size()), &t));
  EXPECT_TRUE(xb_addr64_equal(&t.dest, &other));
  // an invalid message names nobody
  const xb_addr64_t third = xb_addr64_from_u64(0x0013A20055667788ull);
  from_coord({TAM_COORD_SET_LEDS, 5}, &third);
  EXPECT_TRUE(xb_addr64_equal(&app.coord, &other));
}

TEST_F(TamApp, XbeeRebootRepeatsTheNetworkSetting) {
  ready();
  f.frames.clear();
  feed(Bytes(TAM_GOLDEN_MODEM_RESET_FD, TAM_GOLDEN_MODEM_RESET_FD + 2));
  xb_at_command_t c;
  ASSERT_TRUE(last_at(&c));
  EXPECT_EQ(std::string(c.cmd, 2), "ID");
}

TEST_F(TamApp, ByteByByteGarbageNeverHangsOrCrashes) {
  ready();
  uint32_t rng = 1;
  for (int i = 0; i < 20000; ++i) {
    rng = rng * 1103515245u + 12345u;
    tam_app_uart_byte(&app, static_cast<uint8_t>(rng >> 16), now);
    if (i % 100 == 0) advance(10);
  }
  EXPECT_GT(app.dec.dropped + app.dec.bad_checksum + app.dec.oversize + app.dec.truncated + app.dec.bad_escape, 0u);
  from_coord({TAM_COORD_SET_LEDS, 7, 7, 7});
  EXPECT_EQ(tlc_model_output(&f.tlc, 0), 7);
}

}  // namespace
}  // namespace tam_test
