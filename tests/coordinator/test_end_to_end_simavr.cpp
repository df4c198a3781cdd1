// End to end with the real TAM firmware: the coordinator's core on the slave
// end of a pseudo-terminal (SerialPort, as in the lab); on the master end the
// test's model of the XBee mesh: it plays the coordinator's XBee (AT, ND,
// transmit status) and each TAM's XBee (ID, DN "COORD", transmit status),
// carrying transmit requests across as receive packets. Behind it, TAM
// firmware images in simavr (tests/tam/sim). A simulated robot enters a TAM
// (light barriers), listens to its IR LED and answers with its ID by IR; the
// experiment's feedback must come back as ircom words and be in the notebook.
// Time is simavr's: the coordinator's clock is the TAMs' simulated time.
#include <gtest/gtest.h>

#include <memory>

#include "support/fake_rig.hpp"
#include "support/fd_stream.hpp"
#include "tam_simavr.h"
#include "tsswarm/coordinator/serial_port.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::coordinator::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

// One TAM: its firmware in simavr and its XBee as the mesh model plays it.
struct SimTam {
  std::unique_ptr<tam_sim_t, void (*)(tam_sim_t*)> sim{nullptr, tam_sim_destroy};
  std::uint64_t address = 0;
  std::string ni;
  xb_decoder_t dec{};
  bool was_in_reset = false;
  bool on_air = false;            // its XBee has been configured (answers ND)
  std::vector<std::uint8_t> ir;   // ircom words its LED sent, decoded by the robot
  int robot_id = -1;              // the robot inside, -1 = none
  double next_robot_word_s = 0;

  void send_fd(const Bytes& fd) {
    Bytes w(XB_ENCODED_MAX(XB_MAX_FRAME_DATA));
    w.resize(xb_encode(w.data(), w.size(), fd.data(), static_cast<std::uint16_t>(fd.size())));
    tam_sim_uart_send(sim.get(), w.data(), w.size());
  }
};

class SimMesh {
 public:
  SimMesh(int m, Config& cfg) {
    for (int k = 0; k < m; ++k) {
      auto t = std::make_unique<SimTam>();
      tam_sim_config_t c = tam_sim_default_config();
      c.wall_timeout_s = 30;
      char err[256] = {0};
      t->sim.reset(tam_sim_create(&c, err, sizeof err));
      if (!t->sim) throw std::runtime_error(err);
      t->address = tam_address(k);
      t->ni = cfg.tams[static_cast<std::size_t>(k)];
      xb_decoder_init(&t->dec);
      tams.push_back(std::move(t));
    }
    cfg.port = pty.slave_path;
    xbee.on_transmit = [this](std::uint64_t dest, const Bytes& payload) {
      for (auto& t : tams) {
        if (t->address != dest || !t->on_air) continue;
        std::array<std::uint8_t, XB_MAX_FRAME_DATA> fd{};
        const xb_addr64_t src = xb_addr64_from_u64(kCoordAddress);
        const auto n = xb_build_rx_packet(fd.data(), fd.size(), &src, 0x01, payload.data(),
                                          static_cast<std::uint8_t>(payload.size()));
        t->send_fd(Bytes(fd.begin(), fd.begin() + n));
        return true;
      }
      return false;
    };
  }

  double now_s() const { return static_cast<double>(tam_sim_now_us(tams[0]->sim.get())) / 1e6; }

  // 1 ms of every TAM's time; the radio in both directions; the robot.
  void run_ms(int ms, Coordinator* c) {
    for (int i = 0; i < ms; ++i) {
      for (auto& t : tams) {
        const int st = tam_sim_run_us(t->sim.get(), 1000);
        ASSERT_EQ(st, TAM_SIM_RUNNING) << t->ni;
        tam_side(*t);
        robot(*t);
      }
      xbee.pump();
      if (c && ++ticks_ % 10 == 0) c->tick(now_s(), 1.8e9 + now_s());  // the coordinator's 10 ms loop
    }
  }

  Pty pty;
  FdStream master{pty.master};
  ScriptedXbee xbee{master};
  std::vector<std::unique_ptr<SimTam>> tams;

 private:
  // The TAM's own XBee: reset -> modem status; ID, DN "COORD"; transmit
  // requests to the coordinator become receive packets at the coordinator.
  void tam_side(SimTam& t) {
    const bool in_reset = tam_sim_xbee_in_reset(t.sim.get()) != 0;
    if (t.was_in_reset && !in_reset) {
      std::array<std::uint8_t, 4> ms{};
      const auto n = xb_build_modem_status(ms.data(), ms.size(), XB_MODEM_HW_RESET);
      t.send_fd(Bytes(ms.begin(), ms.begin() + n));
    }
    t.was_in_reset = in_reset;
    std::array<std::uint8_t, 256> buf{};
    std::size_t n;
    while ((n = tam_sim_uart_recv(t.sim.get(), buf.data(), buf.size())) > 0)
      for (std::size_t i = 0; i < n; ++i)
        if (xb_decoder_push(&t.dec, buf[i])) frame_from_tam(t, Bytes(t.dec.buf, t.dec.buf + t.dec.len));
  }

  void frame_from_tam(SimTam& t, const Bytes& fd) {
    xb_at_command_t at{};
    xb_tx_request_t tx{};
    std::array<std::uint8_t, 64> out{};
    if (xb_parse_at_command(fd.data(), static_cast<std::uint16_t>(fd.size()), &at)) {
      std::uint16_t n;
      if (at.cmd[0] == 'D' && at.cmd[1] == 'N') {
        const std::string wanted(reinterpret_cast<const char*>(at.param), at.param_len);
        std::array<std::uint8_t, 16> node{};
        const xb_addr64_t coord = xb_addr64_from_u64(kCoordAddress);
        const auto nn = xb_build_node(node.data(), node.size(), XB_DEST16_UNKNOWN, &coord, "", 0);
        n = wanted == "COORD" ? xb_build_at_response(out.data(), out.size(), at.frame_id, at.cmd, XB_AT_STATUS_OK,
                                                     node.data(), static_cast<std::uint8_t>(nn - 1))
                              : xb_build_at_response(out.data(), out.size(), at.frame_id, at.cmd, XB_AT_STATUS_ERROR,
                                                     nullptr, 0);
      } else {
        n = xb_build_at_response(out.data(), out.size(), at.frame_id, at.cmd, XB_AT_STATUS_OK, nullptr, 0);
      }
      t.send_fd(Bytes(out.begin(), out.begin() + n));
      if (!t.on_air) {
        t.on_air = true;  // configured: it answers the coordinator's ND from now on
        xbee.nodes.push_back({t.address, t.ni});
      }
      return;
    }
    if (xb_parse_tx_request(fd.data(), static_cast<std::uint16_t>(fd.size()), &tx)) {
      const bool to_coord = xb_addr64_to_u64(&tx.dest) == kCoordAddress;
      if (to_coord) xbee.receive_from(t.address, Bytes(tx.data, tx.data + tx.data_len));
      const auto n = xb_build_tx_status(out.data(), out.size(), tx.frame_id, 0,
                                        to_coord ? XB_DELIVERY_OK : XB_DELIVERY_ROUTE_NOT_FOUND, 0);
      if (tx.frame_id != 0) t.send_fd(Bytes(out.begin(), out.begin() + n));
    }
  }

  // The robot inside (if any): hears the TAM's IR words; once greeted it
  // repeats its ID every 100 ms (its control step), as the Mark I robot does.
  void robot(SimTam& t) {
    std::array<std::uint8_t, 16> got{};
    const auto n = tam_sim_ir_recv(t.sim.get(), got.data(), got.size());
    t.ir.insert(t.ir.end(), got.begin(), got.begin() + static_cast<long>(n));
    if (t.robot_id < 0) return;
    bool greeted = false;
    for (const auto b : t.ir) greeted = greeted || b == TAM_ROBOT_HELLO;
    const double now = static_cast<double>(tam_sim_now_us(t.sim.get())) / 1e6;
    if (greeted && now >= t.next_robot_word_s && tam_sim_ir_send_idle(t.sim.get())) {
      tam_sim_ir_send(t.sim.get(), static_cast<std::uint8_t>(t.robot_id));
      t.next_robot_word_s = now + 0.1;
    }
  }

  long long ticks_ = 0;
};

TEST(CoordEndToEndSimavr, TamFirmwareImagesAreDiscoveredColouredAndAnswerARobot) {
  const auto dir = test_dir();
  Config cfg = test_config(dir, 2);
  cfg.nd_window_s = 0.3;
  cfg.discovery_period_s = 5;
  cfg.task_duration_s = 0.6;
  cfg.target_sequences = 1;
  cfg.transmit_timeout_s = 1.0;
  SimMesh mesh(2, cfg);
  SerialPort port(cfg.port, cfg.baud);
  Notebook nb(cfg.notebook);
  Coordinator c(cfg, port, nb);
  c.open({}, mesh.now_s(), 1.8e9);

  // Boot (XBee reset, ID, DN COORD), discovery, the first reports: start.
  for (int i = 0; i < 300 && c.phase() == Phase::waiting_for_tams; ++i) mesh.run_ms(10, &c);
  ASSERT_EQ(c.phase(), Phase::running) << "the TAMs were not discovered within 3 s of TAM time";
  mesh.run_ms(150, &c);
  const auto& rec = c.experiment().record();
  for (int k = 0; k < 2; ++k) {
    const auto rgb = hal::colour_rgb(rec.tam_colours[static_cast<std::size_t>(k)]);
    tam_sim_t* s = mesh.tams[static_cast<std::size_t>(k)]->sim.get();
    for (std::uint8_t led = 0; led < 4; ++led) {  // 3 body LEDs + the top one, channels R G B each
      EXPECT_EQ(tam_sim_tlc_output(s, static_cast<std::uint8_t>(3 * led)), rgb.r) << "TAM " << k << " LED " << +led;
      EXPECT_EQ(tam_sim_tlc_output(s, static_cast<std::uint8_t>(3 * led + 1)), rgb.g);
      EXPECT_EQ(tam_sim_tlc_output(s, static_cast<std::uint8_t>(3 * led + 2)), rgb.b);
    }
  }

  // A robot (ID 0x2A) enters the first TAM of the hidden sequence.
  const int k = rec.hidden_tams[0];
  SimTam& tam = *mesh.tams[static_cast<std::size_t>(k)];
  tam_sim_set_barriers(tam.sim.get(), 0, 1);
  tam.robot_id = 0x2A;
  const auto has = [&](std::uint8_t b) { return std::find(tam.ir.begin(), tam.ir.end(), b) != tam.ir.end(); };
  for (int i = 0; i < 400 && !has(TAM_ROBOT_RIGHT) && !has(TAM_ROBOT_WRONG); ++i) mesh.run_ms(10, &c);
  ASSERT_TRUE(has(TAM_ROBOT_RIGHT)) << "no RIGHT on the IR link within 4 s; got " << tam.ir.size() << " words";
  // The words in order: HELLO ..., WORKING ..., RIGHT; none rejected.
  std::vector<std::uint8_t> distinct;
  for (const auto b : tam.ir)
    if (distinct.empty() || distinct.back() != b) distinct.push_back(b);
  EXPECT_EQ(distinct, (std::vector<std::uint8_t>{TAM_ROBOT_HELLO, TAM_ROBOT_WORKING, TAM_ROBOT_RIGHT}));
  EXPECT_EQ(tam_sim_ir_rejected(tam.sim.get()), 0u);
  // The waveform: one word every 200 ms while the robot is inside.
  std::vector<tam_sim_edge_t> edges(65536);
  edges.resize(tam_sim_ir_edges(tam.sim.get(), edges.data(), edges.size()));
  std::vector<double> gaps_ms;
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].t_ns - edges[i - 1].t_ns > 50000000ull)
      gaps_ms.push_back(static_cast<double>(edges[i].t_ns - edges[i - 1].t_ns) / 1e6);
  ASSERT_GE(gaps_ms.size(), 3u);
  std::vector<std::uint64_t> starts{edges[0].t_ns};
  for (std::size_t i = 1; i < edges.size(); ++i)
    if (edges[i].t_ns - edges[i - 1].t_ns > 50000000ull) starts.push_back(edges[i].t_ns);
  int on_period = 0;
  for (std::size_t i = 1; i < starts.size(); ++i)
    on_period += std::abs(static_cast<double>(starts[i] - starts[i - 1]) / 1e6 - 200.0) < 3.0 ? 1 : 0;
  // A new byte may start its first word off the 200 ms grid; repeats keep it.
  EXPECT_GE(2 * on_period, static_cast<int>(starts.size()) - 1) << "words not 200 ms apart";
  EXPECT_EQ(c.experiment().record().tasks_right, 1);
  EXPECT_EQ(c.experiment().ledger().progress(0x2A), 1);

  // The robot leaves; the TAM falls silent.
  tam_sim_set_barriers(tam.sim.get(), 0, 0);
  tam.robot_id = -1;
  mesh.run_ms(800, &c);
  tam.ir.clear();
  mesh.run_ms(400, &c);
  EXPECT_TRUE(tam.ir.empty()) << "the TAM still sends to a robot that left";

  // The same robot comes back to the same TAM: its ID is the byte this TAM
  // heard last, so only the count tells it is new (the firmware does not
  // report a count change alone; the coordinator polls while greeting). It is
  // now the wrong TAM (progress 1): WRONG, well before the 10 s report.
  tam.ir.clear();
  tam_sim_set_barriers(tam.sim.get(), 0, 1);
  tam.robot_id = 0x2A;
  const double back_s = mesh.now_s();
  for (int i = 0; i < 400 && !has(TAM_ROBOT_WRONG); ++i) mesh.run_ms(10, &c);
  ASSERT_TRUE(has(TAM_ROBOT_WRONG)) << "the returning robot got no verdict";
  EXPECT_LT(mesh.now_s() - back_s, 3.0);
  EXPECT_EQ(c.experiment().record().tasks_wrong, 1);
  tam_sim_set_barriers(tam.sim.get(), 0, 0);
  tam.robot_id = -1;
  mesh.run_ms(600, &c);

  // The notebook has it all, with the TAM and the robot's ID.
  const auto lines = Notebook::read(cfg.notebook);
  int discovered = 0, entered = 0, left = 0, id_bytes = 0, right = 0;
  for (const auto& l : lines) {
    const std::string e = l.value("event", "");
    discovered += e == "tam_discovered";
    entered += e == "robot_entered" && l["tam"] == k;
    left += e == "robot_left" && l["tam"] == k;
    id_bytes += e == "robot_byte" && l["byte"] == 0x2A;
    right += e == "task_completed" && l["verdict"] == "right" && l["robot"] == 0x2A;
  }
  EXPECT_EQ(discovered, 2);
  EXPECT_EQ(entered, 2);
  EXPECT_EQ(left, 2);
  EXPECT_GE(id_bytes, 2);
  EXPECT_EQ(right, 1);
  EXPECT_EQ(c.link_counters().checksum_errors, 0u);
  EXPECT_EQ(c.counters().corrupt_messages, 0u);
}

}  // namespace
}  // namespace tsswarm::coordinator::test
