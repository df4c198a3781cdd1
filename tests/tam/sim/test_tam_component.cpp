// The real TAM firmware image in simavr (tam_simavr.h) with a scripted XBee:
// boot and discovery, state reports, SET_LEDS at the LED driver, a robot's
// arrival, WRITE_ROBOT's IR waveform, a robot's IR byte, shutdown, and two
// TAMs in one process.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "tam_simavr.h"
#include "tsswarm/protocol/tam_coord.h"
#include "tsswarm/protocol/tam_coord_golden.h"
#include "tsswarm/protocol/tam_robot.h"
#include "tsswarm/protocol/xbee_api.h"

namespace {

using Bytes = std::vector<uint8_t>;

// A scripted XBee radio in front of one simulated TAM: answers ID and DN,
// acknowledges every transmit request and collects the TAM's messages.
class Tam {
 public:
  explicit Tam(uint8_t network = 0, bool answer_dn = true) : answer_dn_(answer_dn) {
    tam_sim_config_t cfg = tam_sim_default_config();
    cfg.network = network;
    char err[256] = {0};
    sim_.reset(tam_sim_create(&cfg, err, sizeof err));
    if (!sim_) ADD_FAILURE() << err;
    xb_decoder_init(&dec_);
    coord_ = xb_addr64_from_u64(TAM_GOLDEN_COORD_ADDR);
  }
  tam_sim_t* sim() { return sim_.get(); }

  // Runs `ms` of TAM time in 1 ms steps, playing the radio.
  int run_ms(uint32_t ms) {
    int st = TAM_SIM_RUNNING;
    for (uint32_t i = 0; i < ms && st == TAM_SIM_RUNNING; ++i) {
      st = tam_sim_run_us(sim(), 1000);
      bool in_reset = tam_sim_xbee_in_reset(sim()) != 0;
      if (was_in_reset_ && !in_reset) send_fd(Bytes(TAM_GOLDEN_MODEM_RESET_FD, TAM_GOLDEN_MODEM_RESET_FD + 2));
      was_in_reset_ = in_reset;
      uint8_t buf[256];
      size_t n;
      while ((n = tam_sim_uart_recv(sim(), buf, sizeof buf)) > 0)
        for (size_t k = 0; k < n; ++k)
          if (xb_decoder_push(&dec_, buf[k])) on_frame(Bytes(dec_.buf, dec_.buf + dec_.len));
    }
    EXPECT_NE(st, TAM_SIM_CRASHED);
    EXPECT_NE(st, TAM_SIM_WALL_TIMEOUT);
    return st;
  }
  void send_fd(const Bytes& fd) {
    Bytes w(XB_ENCODED_MAX(fd.size()));
    w.resize(xb_encode(w.data(), w.size(), fd.data(), static_cast<uint16_t>(fd.size())));
    tam_sim_uart_send(sim(), w.data(), w.size());
  }
  void command(const Bytes& msg) {
    uint8_t fd[XB_MAX_FRAME_DATA];
    uint16_t n = xb_build_rx_packet(fd, sizeof fd, &coord_, 0x01, msg.data(), static_cast<uint8_t>(msg.size()));
    send_fd(Bytes(fd, fd + n));
  }
  bool ready_within(uint32_t ms) {
    for (uint32_t t = 0; t < ms; t += 10) {
      run_ms(10);
      if (!states.empty()) return true;
    }
    return false;
  }

  std::vector<xb_at_command_t> at;  // param pointers are not kept
  std::vector<Bytes> at_params;
  std::vector<tam_state_msg_t> states;
  std::vector<tam_diag_msg_t> diags;

 private:
  void on_frame(const Bytes& fd) {
    xb_at_command_t c;
    xb_tx_request_t t;
    if (xb_parse_at_command(fd.data(), static_cast<uint16_t>(fd.size()), &c)) {
      at.push_back(c);
      at_params.emplace_back(c.param, c.param + c.param_len);
      uint8_t out[64];
      uint16_t n = 0;
      if (c.cmd[0] == 'D' && c.cmd[1] == 'N') {
        uint8_t node[16];
        uint16_t nn = xb_build_node(node, sizeof node, 0xFFFE, &coord_, "", 0);
        n = answer_dn_ ? xb_build_at_response(out, sizeof out, c.frame_id, c.cmd, XB_AT_STATUS_OK, node,
                                              static_cast<uint8_t>(nn - 1))
                       : xb_build_at_response(out, sizeof out, c.frame_id, c.cmd, XB_AT_STATUS_ERROR, nullptr, 0);
      } else {
        n = xb_build_at_response(out, sizeof out, c.frame_id, c.cmd, XB_AT_STATUS_OK, nullptr, 0);
      }
      send_fd(Bytes(out, out + n));
    } else if (xb_parse_tx_request(fd.data(), static_cast<uint16_t>(fd.size()), &t)) {
      EXPECT_TRUE(xb_addr64_equal(&t.dest, &coord_));
      tam_state_msg_t s;
      tam_diag_msg_t d;
      if (tam_coord_unpack_state(t.data, t.data_len, &s)) states.push_back(s);
      if (tam_coord_unpack_diag(t.data, t.data_len, &d)) diags.push_back(d);
      uint8_t out[8];
      send_fd(Bytes(out, out + xb_build_tx_status(out, sizeof out, t.frame_id, 0, XB_DELIVERY_OK, 0)));
    }
  }
  struct Del {
    void operator()(tam_sim_t* s) const { tam_sim_destroy(s); }
  };
  std::unique_ptr<tam_sim_t, Del> sim_;
  xb_decoder_t dec_;
  xb_addr64_t coord_;
  bool answer_dn_;
  bool was_in_reset_ = false;
};

TEST(TamComponent, BootResetsTheXbeeSetsTheNetworkAndFindsTheCoordinator) {
  Tam tam(1);
  ASSERT_TRUE(tam.sim());
  ASSERT_TRUE(tam.ready_within(500));
  EXPECT_EQ(tam_sim_xbee_reset_pulses(tam.sim()), 1u);
  EXPECT_TRUE(tam_sim_power_on(tam.sim()));
  ASSERT_GE(tam.at.size(), 2u);
  EXPECT_EQ(std::string(tam.at[0].cmd, 2), "ID");
  EXPECT_EQ(tam.at_params[0], (Bytes{0x2A, 0x11}));  // DIP switch 1
  EXPECT_EQ(std::string(tam.at[1].cmd, 2), "DN");
  EXPECT_EQ(tam.at_params[1], (Bytes{'C', 'O', 'O', 'R', 'D'}));
  const tam_state_msg_t& s = tam.states[0];
  EXPECT_NE(s.flags & TAM_STATE_FLAG_BOOT, 0);
  EXPECT_EQ(s.present, 0);
  EXPECT_EQ(s.extended, 1);
}

TEST(TamComponent, NoCoordinatorIsRetriedWhileTheTamKeepsRunning) {
  Tam tam(0, /*answer_dn=*/false);
  ASSERT_TRUE(tam.sim());
  tam.run_ms(2500);
  int dn = 0;
  for (auto& c : tam.at) dn += c.cmd[0] == 'D';
  EXPECT_EQ(dn, 2);  // at once, then after the 1 s back-off
  EXPECT_TRUE(tam.states.empty());
  EXPECT_EQ(tam_sim_state(tam.sim()), TAM_SIM_RUNNING);
}

TEST(TamComponent, StateReportCarriesTheBatteryVoltage) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam_sim_set_battery_mv(tam.sim(), 3400);  // below the warning threshold
  tam.run_ms(1200);
  ASSERT_FALSE(tam.states.empty());
  const tam_state_msg_t& s = tam.states.back();
  EXPECT_NE(s.flags & TAM_STATE_FLAG_BATTERY_LOW, 0);
  EXPECT_NEAR(s.battery_mv, 3400, 15);  // 10-bit ADC, 3.3 V reference, 1:2 divider
}

TEST(TamComponent, SetLedsReachesTheLedDriverRegisters) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  size_t n0 = tam.states.size();
  tam.command({TAM_COORD_SET_LEDS, 0x11, 0x7D, 0xC0});  // bytes that need escaping
  tam.run_ms(120);  // 17 bytes in, 27 out, at 9600 baud
  uint8_t regs[TAM_SIM_TLC_REGS];
  tam_sim_tlc_regs(tam.sim(), regs);
  EXPECT_EQ(regs[0x00] & 0x10, 0);  // oscillator on
  EXPECT_EQ(regs[0x14], 0xAA);
  for (uint8_t k = 0; k < 4; ++k) {
    EXPECT_EQ(tam_sim_tlc_output(tam.sim(), uint8_t(3 * k)), 0x11);
    EXPECT_EQ(tam_sim_tlc_output(tam.sim(), uint8_t(3 * k + 1)), 0x7D);
    EXPECT_EQ(tam_sim_tlc_output(tam.sim(), uint8_t(3 * k + 2)), 0xC0);
  }
  ASSERT_GT(tam.states.size(), n0);
  EXPECT_EQ(tam.states.back().r, 0x11);
  EXPECT_EQ(tam.states.back().g, 0x7D);
  EXPECT_EQ(tam.states.back().b, 0xC0);
  EXPECT_EQ(tam.states.back().flags & TAM_STATE_FLAG_BOOT, 0);
}

TEST(TamComponent, ARobotsArrivalAndDepartureAreReported) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam_sim_set_barriers(tam.sim(), 0, 1);
  tam.run_ms(8 * 50 + 120);
  ASSERT_FALSE(tam.states.empty());
  EXPECT_EQ(tam.states.back().present, 1);
  tam_sim_set_barriers(tam.sim(), 0, 0);
  tam.run_ms(8 * 50 + 120);
  EXPECT_EQ(tam.states.back().present, 0);
}

TEST(TamComponent, WriteRobotProducesTheIrcomWaveformEvery200ms) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam_sim_set_barriers(tam.sim(), 0, 1);
  tam.run_ms(8 * 50 + 100);
  tam_sim_edge_t e[4096];
  tam_sim_ir_edges(tam.sim(), e, 4096);  // nothing sent yet, drop
  uint8_t got[64];
  ASSERT_EQ(tam_sim_ir_recv(tam.sim(), got, sizeof got), 0u);
  tam.command({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_HELLO});
  tam.run_ms(650);
  size_t nb = tam_sim_ir_recv(tam.sim(), got, sizeof got);
  ASSERT_GE(nb, 3u);
  ASSERT_LE(nb, 4u);
  for (size_t i = 0; i < nb; ++i) EXPECT_EQ(got[i], TAM_ROBOT_HELLO);
  EXPECT_EQ(tam_sim_ir_rejected(tam.sim()), 0u);
  size_t ne = tam_sim_ir_edges(tam.sim(), e, 4096);
  ASSERT_GT(ne, 40u);
  // the first sync symbol is a mark: the LED toggles every ~0.26 ms (0.1 ms tick grid)
  for (size_t i = 1; i < 10; ++i) {
    double dt_us = double(e[i].t_ns - e[i - 1].t_ns) / 1000.0;
    EXPECT_GE(dt_us, 190.0) << i;
    EXPECT_LE(dt_us, 310.0) << i;
  }
  EXPECT_EQ(e[0].level, 1);
  // words start 200 ms apart: find the gaps longer than 50 ms
  std::vector<uint64_t> starts{e[0].t_ns};
  for (size_t i = 1; i < ne; ++i)
    if (e[i].t_ns - e[i - 1].t_ns > 50000000ull) starts.push_back(e[i].t_ns);
  ASSERT_GE(starts.size(), 3u);
  for (size_t i = 1; i < starts.size(); ++i) {
    double dt_ms = double(starts[i] - starts[i - 1]) / 1e6;
    EXPECT_NEAR(dt_ms, 200.0, 3.0) << i;
  }
  EXPECT_NE(tam.states.back().flags & TAM_STATE_FLAG_IR_SENDING, 0);
}

TEST(TamComponent, ARobotsIrByteIsDecodedAndReported) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam_sim_ir_send(tam.sim(), 0x2A);
  tam.run_ms(100);
  ASSERT_FALSE(tam.states.empty());
  EXPECT_EQ(tam.states.back().robot_byte, 0x2A);
  EXPECT_EQ(tam.states.back().robot_count, 1);
  // the same byte again: only the count tells it apart (reported with the next state)
  tam_sim_ir_send(tam.sim(), 0x2A);
  tam_sim_ir_send(tam.sim(), 0x81);
  tam.run_ms(120);
  EXPECT_EQ(tam.states.back().robot_byte, 0x81);
  EXPECT_EQ(tam.states.back().robot_count, 3);
}

TEST(TamComponent, ShutdownPowersOffAndStopsTheFirmware) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam.command({TAM_COORD_SET_LEDS, 255, 255, 255});
  tam.run_ms(60);
  EXPECT_EQ(tam_sim_tlc_output(tam.sim(), 0), 255);
  tam.command({TAM_COORD_SHUTDOWN});
  int st = tam.run_ms(500);
  EXPECT_EQ(st, TAM_SIM_STOPPED);
  EXPECT_FALSE(tam_sim_power_on(tam.sim()));
  EXPECT_EQ(tam_sim_tlc_output(tam.sim(), 0), 0);
}

TEST(TamComponent, GarbageOnTheUartIsCountedAndReported) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  const uint8_t junk[] = {0x7E, 0x00, 0x03, 0x90, 0x01, 0x7E, 0x00, 0x02, 0x8A, 0x00, 0x00, 0x55};
  tam_sim_uart_send(tam.sim(), junk, sizeof junk);
  tam.command({42});
  tam.command({TAM_COORD_GET_DIAG});
  tam.run_ms(150);
  ASSERT_FALSE(tam.diags.empty());
  const tam_diag_msg_t& d = tam.diags.back();
  EXPECT_EQ(d.counters[TAM_DIAG_C_XB_TRUNCATED], 1u);
  EXPECT_EQ(d.counters[TAM_DIAG_C_XB_BAD_CHECKSUM], 1u);
  EXPECT_EQ(d.counters[TAM_DIAG_C_UNKNOWN_TYPE], 1u);
  EXPECT_EQ(d.counters[TAM_DIAG_C_I2C_FAILED], 0u);
}

TEST(TamComponent, TwoTamsRunSideBySideInOneProcess) {
  Tam a(2), b(3);
  ASSERT_TRUE(a.sim() && b.sim());
  for (int i = 0; i < 50 && (a.states.empty() || b.states.empty()); ++i) {
    a.run_ms(10);
    b.run_ms(10);
  }
  ASSERT_FALSE(a.states.empty());
  ASSERT_FALSE(b.states.empty());
  EXPECT_EQ(a.at_params[0], (Bytes{0x2A, 0x12}));
  EXPECT_EQ(b.at_params[0], (Bytes{0x2A, 0x13}));
  a.command({TAM_COORD_SET_LEDS, 1, 0, 0});
  b.command({TAM_COORD_SET_LEDS, 0, 0, 2});
  a.run_ms(60);
  b.run_ms(60);
  EXPECT_EQ(tam_sim_tlc_output(a.sim(), 0), 1);
  EXPECT_EQ(tam_sim_tlc_output(b.sim(), 0), 0);
  EXPECT_EQ(tam_sim_tlc_output(b.sim(), 2), 2);
}

TEST(TamComponent, ARobotLeavingMidDialogueIsCountedAndSilencesTheTam) {
  Tam tam;
  ASSERT_TRUE(tam.ready_within(500));
  tam_sim_set_barriers(tam.sim(), 0, 1);
  tam.run_ms(8 * 50 + 100);
  tam.command({TAM_COORD_WRITE_ROBOT, TAM_ROBOT_WORKING});
  tam.run_ms(300);
  uint8_t got[16];
  EXPECT_GE(tam_sim_ir_recv(tam.sim(), got, sizeof got), 1u);
  tam_sim_set_barriers(tam.sim(), 0, 0);  // gone before the answer
  tam.run_ms(8 * 50 + 100);
  tam_sim_ir_recv(tam.sim(), got, sizeof got);
  tam.run_ms(600);
  EXPECT_EQ(tam_sim_ir_recv(tam.sim(), got, sizeof got), 0u) << "silent once the robot has left";
  tam.command({TAM_COORD_GET_DIAG});
  tam.run_ms(150);
  ASSERT_FALSE(tam.diags.empty());
  EXPECT_EQ(tam.diags.back().counters[TAM_DIAG_C_ROBOT_LEFT], 1u);
  EXPECT_EQ(tam.states.back().present, 0);
}

TEST(TamComponent, AMissingImageIsAClearError) {
  tam_sim_config_t cfg = tam_sim_default_config();
  cfg.elf_path = "/nonexistent/tam.elf";
  char err[256] = {0};
  EXPECT_EQ(tam_sim_create(&cfg, err, sizeof err), nullptr);
  EXPECT_NE(std::string(err).find("/nonexistent/tam.elf"), std::string::npos);
}

}  // namespace
