// tam_app_fixture.hpp: the fake hardware and scripted XBee behind the TAM
// logic tests (test_tam_app_link.cpp, test_tam_app_robot.cpp).
#pragma once
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pic/ircom_encoder.h"
#include "tam/tam_app.h"
#include "tam/tam_config.h"
#include "tam/tlc59116.h"
#include "tlc59116_model.h"
#include "tsswarm/protocol/tam_coord_golden.h"
#include "tsswarm/protocol/tam_robot.h"

namespace tam_test {

using Bytes = std::vector<uint8_t>;

struct Fake {
  xb_decoder_t dec;  // what the TAM sent
  std::vector<Bytes> frames;
  tlc_model_t tlc;
  bool i2c_ok = true;
  int i2c_calls = 0;
  std::vector<bool> reset_calls;
  std::vector<uint8_t> ir_sent;
  bool busy = false;
  int power_off = 0;
};

inline void f_uart(void* c, const uint8_t* d, uint16_t n) {
  auto* f = static_cast<Fake*>(c);
  for (uint16_t i = 0; i < n; ++i)
    if (xb_decoder_push(&f->dec, d[i])) f->frames.emplace_back(f->dec.buf, f->dec.buf + f->dec.len);
}
inline bool f_i2c(void* c, uint8_t addr, const uint8_t* d, uint8_t n) {
  auto* f = static_cast<Fake*>(c);
  f->i2c_calls++;
  if (!f->i2c_ok || addr != TLC59116_I2C_ADDR) return false;
  tlc_model_start(&f->tlc);
  for (uint8_t i = 0; i < n; ++i) tlc_model_write(&f->tlc, d[i]);
  return true;
}
inline void f_reset(void* c, bool a) { static_cast<Fake*>(c)->reset_calls.push_back(a); }
inline void f_ir(void* c, uint8_t b) { static_cast<Fake*>(c)->ir_sent.push_back(b); }
inline bool f_busy(void* c) { return static_cast<Fake*>(c)->busy; }
inline void f_off(void* c) { static_cast<Fake*>(c)->power_off++; }

class TamApp : public ::testing::Test {
 protected:
  Fake f;
  tam_io_t io{};
  tam_app_t app{};
  uint32_t now = 1000;
  const xb_addr64_t coord = xb_addr64_from_u64(TAM_GOLDEN_COORD_ADDR);

  void SetUp() override {
    xb_decoder_init(&f.dec);
    tlc_model_init(&f.tlc);
    io = {&f, f_uart, f_i2c, f_reset, f_ir, f_busy, f_off};
  }
  void boot(uint8_t network = 2) { tam_app_init(&app, &io, network, 0x01, now); }
  void advance(uint32_t ms, uint32_t step = 10) {
    for (uint32_t t = 0; t < ms; t += step) {
      now += step;
      tam_app_step(&app, now);
    }
  }
  void feed_wire(const Bytes& w) {
    for (uint8_t b : w) tam_app_uart_byte(&app, b, now);
  }
  void feed(const Bytes& fd) {
    Bytes w(XB_ENCODED_MAX(fd.size()));
    w.resize(xb_encode(w.data(), w.size(), fd.data(), static_cast<uint16_t>(fd.size())));
    feed_wire(w);
  }
  void from_coord(const Bytes& msg, const xb_addr64_t* src = nullptr) {
    uint8_t fd[XB_MAX_FRAME_DATA];
    uint16_t n = xb_build_rx_packet(fd, sizeof fd, src ? src : &coord, 0x01, msg.data(), static_cast<uint8_t>(msg.size()));
    feed(Bytes(fd, fd + n));
    tam_app_step(&app, now);
  }
  // last AT command sent, or an empty one
  bool last_at(xb_at_command_t* c) {
    for (auto it = f.frames.rbegin(); it != f.frames.rend(); ++it)
      if (xb_parse_at_command(it->data(), static_cast<uint16_t>(it->size()), c)) return true;
    return false;
  }
  std::vector<tam_state_msg_t> states() {
    std::vector<tam_state_msg_t> out;
    for (auto& fr : f.frames) {
      xb_tx_request_t t;
      tam_state_msg_t s;
      if (xb_parse_tx_request(fr.data(), static_cast<uint16_t>(fr.size()), &t) &&
          tam_coord_unpack_state(t.data, t.data_len, &s)) {
        EXPECT_TRUE(xb_addr64_equal(&t.dest, &coord));
        out.push_back(s);
      }
    }
    return out;
  }
  std::vector<tam_diag_msg_t> diags() {
    std::vector<tam_diag_msg_t> out;
    for (auto& fr : f.frames) {
      xb_tx_request_t t;
      tam_diag_msg_t d;
      if (xb_parse_tx_request(fr.data(), static_cast<uint16_t>(fr.size()), &t) &&
          tam_coord_unpack_diag(t.data, t.data_len, &d))
        out.push_back(d);
    }
    return out;
  }
  void answer_at(uint8_t status, const Bytes& data = {}) {
    xb_at_command_t c;
    ASSERT_TRUE(last_at(&c));
    uint8_t fd[64];
    uint16_t n = xb_build_at_response(fd, sizeof fd, c.frame_id, c.cmd, status, data.data(), static_cast<uint8_t>(data.size()));
    feed(Bytes(fd, fd + n));
    tam_app_step(&app, now);
  }
  Bytes dn_answer() {
    uint8_t node[16];
    uint16_t n = xb_build_node(node, sizeof node, 0xFFFE, &coord, "", 0);
    return Bytes(node, node + n - 1);  // MY + address
  }
  // boot to READY
  void ready() {
    boot();
    advance(30);
    feed(Bytes(TAM_GOLDEN_MODEM_RESET_FD, TAM_GOLDEN_MODEM_RESET_FD + 2));
    tam_app_step(&app, now);
    answer_at(XB_AT_STATUS_OK);
    answer_at(XB_AT_STATUS_OK, dn_answer());
    advance(100);
    ASSERT_EQ(app.phase, TAM_PHASE_READY);
  }
  void robot_enters() {
    for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES; ++i) {
      now += TAM_BARRIER_PERIOD_MS;
      tam_app_barriers(&app, false, true, now);
      tam_app_step(&app, now);
    }
  }
  void robot_leaves() {
    for (unsigned i = 0; i < TAM_PRESENCE_SAMPLES; ++i) {
      now += TAM_BARRIER_PERIOD_MS;
      tam_app_barriers(&app, false, false, now);
      tam_app_step(&app, now);
    }
  }
  void ack_all() {
    // acknowledge the newest transmit request
    for (auto it = f.frames.rbegin(); it != f.frames.rend(); ++it) {
      xb_tx_request_t t;
      if (xb_parse_tx_request(it->data(), static_cast<uint16_t>(it->size()), &t)) {
        uint8_t fd[8];
        feed(Bytes(fd, fd + xb_build_tx_status(fd, sizeof fd, t.frame_id, 0, XB_DELIVERY_OK, 0)));
        return;
      }
    }
  }
};

}  // namespace tam_test
