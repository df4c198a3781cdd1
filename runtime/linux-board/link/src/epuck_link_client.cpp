// epuck_link_client.cpp: see epuck_link_client.hpp.
#include "tsswarm/lb/link/epuck_link_client.hpp"

#include <algorithm>
#include <cstdio>

namespace tsswarm::lb {
namespace {

std::string hex32(std::uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08X", static_cast<unsigned>(v));
  return b;
}

const char* type_name(std::uint8_t t) {
  switch (t) {
    case EPL_T_HELLO: return "HELLO";
    case EPL_T_START: return "START";
    case EPL_T_STOP: return "STOP";
    case EPL_T_RESET: return "RESET";
    case EPL_T_ACTUATOR: return "ACTUATOR";
    default: return "frame";
  }
}

const char* nak_name(std::uint8_t c) {
  switch (c) {
    case EPL_NAK_NOT_READY: return "not ready";
    case EPL_NAK_VERSION: return "version";
    case EPL_NAK_BAD_VALUE: return "bad value";
    case EPL_NAK_UNSUPPORTED: return "unsupported";
    default: return "unknown code";
  }
}

}  // namespace

EpuckLinkClient::EpuckLinkClient(ByteTransport& transport, LinkClientConfig cfg)
    : transport_(transport), cfg_(cfg) {
  link_parser_init(&rx_);
  link_writer_init(&writer_);
  cfg_.silent_steps = std::max(1, cfg_.silent_steps);
  cfg_.hello_retry_steps = std::max(1, cfg_.hello_retry_steps);
  cfg_.attempts = std::max(1, cfg_.attempts);
  last_error_ = "dsPIC on " + transport_.name() + ": not connected yet";
}

// ---------------------------------------------------------------- receiving

std::size_t EpuckLinkClient::read_available(int timeout_ms) {
  std::uint8_t buf[256];
  const std::size_t n = transport_.read_some(buf, timeout_ms);
  for (std::size_t i = 0; i < n; ++i) {
    link_parser_push(&rx_, buf[i]);
    while (const link_frame_t* f = link_parser_next(&rx_)) handle(*f);
  }
  return n;
}

// Reads until done(), a read that times out, or a byte budget, so that a
// flood of garbage cannot hold the caller much longer than timeout_ms: the
// line time of the wait (115200 baud: 11.5 bytes/ms) plus two whole frames.
// Non-blocking drains (timeout 0) take what is buffered, up to 4 KiB.
template <class Done>
void EpuckLinkClient::pump(int timeout_ms, Done done) {
  long budget = timeout_ms <= 0 ? 4096L : 12L * timeout_ms + 2L * EPL_MAX_FRAME;
  while (!done() && budget > 0) {
    const std::size_t n = read_available(timeout_ms);
    if (n == 0) {
      if (timeout_ms >= cfg_.idle_flush_ms && link_parser_pending(&rx_)) {
        link_parser_flush(&rx_);  // the line went idle inside a candidate
        while (const link_frame_t* f = link_parser_next(&rx_)) handle(*f);
      }
      break;
    }
    budget -= static_cast<long>(n);
  }
  collect_parser_stats();
}

void EpuckLinkClient::collect_parser_stats() {
  const link_stats_t& s = rx_.stats;
  n_.bad_crc += static_cast<std::uint16_t>(s.bad_crc - seen_.bad_crc);
  n_.bad_length += static_cast<std::uint16_t>(s.bad_length - seen_.bad_length);
  n_.unknown_type += static_cast<std::uint16_t>(s.unknown_type - seen_.unknown_type);
  n_.seq_gaps += static_cast<std::uint16_t>(s.seq_gaps - seen_.seq_gaps);
  n_.discarded += static_cast<std::uint16_t>(s.discarded - seen_.discarded);
  n_.frames_received += static_cast<std::uint16_t>(s.frames - seen_.frames);
  seen_ = s;
}

void EpuckLinkClient::handle(const link_frame_t& f) {
  switch (f.type) {
    case EPL_T_HELLO: on_hello(f); break;
    case EPL_T_SENSOR: on_sensor(f); break;
    case EPL_T_ACK:
    case EPL_T_NAK: {
      epl_ack_t a{};
      if (!epl_unpack_ack(f.payload, f.len, &a)) break;
      const bool nak = f.type == EPL_T_NAK;
      if (nak) n_.naks++;
      if (want_ack_ && a.type == want_type_ && a.seq == want_seq_) {
        got_ack_ = true;
        ack_code_ = nak ? std::max<std::uint8_t>(a.code, 1) : 0;
      }
      if (state_ == State::awaiting_start && a.type == EPL_T_START && a.seq == start_seq_) {
        if (!nak) {
          state_ = State::running;
          degraded_ = false;
          missed_ = 0;
          fw_known_ = false;
          act_sent_ = false;
          n_.handshakes++;
        } else if (a.code == EPL_NAK_VERSION) {
          fail("dsPIC on " + device() + ": refused START: protocol version mismatch");
        } else {
          state_ = State::awaiting_hello;  // it lost our HELLO: start over
        }
      } else if (nak && a.type == EPL_T_ACTUATOR && state_ == State::running) {
        enter_degraded("dsPIC on " + device() + ": refused ACTUATOR (" + nak_name(a.code) +
                       "): it lost the session");
        begin_handshake();
      }
      break;
    }
    default: break;  // host-bound types only; the parser dropped unknown ones
  }
}

void EpuckLinkClient::on_hello(const link_frame_t& f) {
  epl_hello_t h{};
  if (!epl_unpack_hello(f.payload, f.len, &h)) return;
  if (h.version != EPL_VERSION) {
    fail("dsPIC on " + device() + ": speaks link protocol version " + std::to_string(h.version) +
         ", this host speaks " + std::to_string(EPL_VERSION) + " (reflash the firmware or update the runtime)");
    return;
  }
  if (cfg_.expected_firmware_build_id && h.build_id != *cfg_.expected_firmware_build_id) {
    fail("dsPIC on " + device() + ": firmware build id " + hex32(h.build_id) + ", configuration expects " +
         hex32(*cfg_.expected_firmware_build_id));
    return;
  }
  switch (state_) {
    case State::awaiting_hello:
    case State::failed:
      fw_hello_ = h;
      send_start();
      state_ = State::awaiting_start;
      break;
    case State::awaiting_start: fw_hello_ = h; break;  // a duplicate answer to a resent HELLO
    case State::running:
      n_.firmware_restarts++;
      enter_degraded("dsPIC on " + device() + ": restarted (unsolicited HELLO); handshaking again");
      begin_handshake();
      break;
    case State::stopped:
      n_.firmware_restarts++;
      state_ = State::idle;
      break;
    case State::idle: fw_hello_ = h; break;
  }
}

void EpuckLinkClient::on_sensor(const link_frame_t& f) {
  if (state_ != State::running) return;  // not our session yet: never applied
  epl_sensor_t v{};
  if (!epl_unpack_sensor(f.payload, f.len, &v)) return;
  sensor_ = v;
  fresh_ = true;
  have_sensor_ = true;
  n_.sensor_frames++;
  missed_ = 0;
  if ((v.flags & EPL_SEN_PROX_VALID) != 0) {
    std::copy(std::begin(v.prox), std::end(v.prox), prox_.begin());
    prox_known_ = true;
  }
  if ((v.flags & EPL_SEN_WATCHDOG) != 0) n_.watchdog_frames++;
  ircom_in_.insert(ircom_in_.end(), v.ircom, v.ircom + v.ircom_count);
  for (std::size_t i = 0; i < EPL_ERR_COUNT; ++i) {
    if (fw_known_) fw_total_[i] += static_cast<std::uint16_t>(v.errors[i] - fw_raw_[i]);
    fw_raw_[i] = v.errors[i];
  }
  fw_known_ = true;
  if (act_sent_ && v.actuator_seq != last_act_seq_) n_.actuator_not_applied++;
}

// ---------------------------------------------------------------- sending

std::uint8_t EpuckLinkClient::send(std::uint8_t type, const std::uint8_t* payload, std::uint8_t len) {
  link_tx_t tx;
  link_tx_init(&tx);
  if (!link_writer_append(&writer_, &tx, type, payload, len))
    throw LinkError("dsPIC on " + device() + ": cannot encode a " + type_name(type) + " frame");
  transport_.write(std::span<const std::uint8_t>(tx.buf, tx.len));
  return tx.buf[EPL_OFF_SEQ];
}

void EpuckLinkClient::send_hello() {
  epl_hello_t h{};
  h.version = static_cast<std::uint8_t>(EPL_VERSION);
  h.max_payload = static_cast<std::uint8_t>(EPL_MAX_PAYLOAD);
  h.build_id = cfg_.host_build_id;
  h.watchdog_ms = cfg_.watchdog_ms;
  std::uint8_t p[EPL_HELLO_LEN];
  send(EPL_T_HELLO, p, epl_pack_hello(p, &h));
}

void EpuckLinkClient::send_start() {
  std::uint8_t p[EPL_START_LEN];
  start_seq_ = send(EPL_T_START, p, epl_pack_start(p, cfg_.period_ms));
}

void EpuckLinkClient::begin_handshake() {
  state_ = State::awaiting_hello;
  hello_step_ = step_;
  send_hello();
}

void EpuckLinkClient::enter_degraded(const std::string& why) {
  if (!degraded_) n_.degraded_entries++;
  degraded_ = true;
  last_error_ = why;
  cmd_ = LinkCommand{};  // never resume on orders from before the fault
  ircom_out_.clear();
  ++epoch_;
  sensor_ = epl_sensor_t{};
  prox_ = {};
  prox_known_ = false;
  have_sensor_ = false;
  ircom_in_.clear();
}

void EpuckLinkClient::fail(const std::string& why) {
  enter_degraded(why);
  state_ = State::failed;
}

// ---------------------------------------------------------------- commands

void EpuckLinkClient::await_ack(std::uint8_t type, std::uint8_t seq, const char* what) {
  want_ack_ = true;
  want_type_ = type;
  want_seq_ = seq;
  got_ack_ = false;
  pump(cfg_.reply_timeout_ms, [&] { return got_ack_; });
  want_ack_ = false;
  if (got_ack_ && ack_code_ != 0)
    throw LinkError("dsPIC on " + device() + ": refused " + what + " (" + nak_name(ack_code_) + ")");
}

void EpuckLinkClient::connect() {
  ircom_in_.clear();
  for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
    begin_handshake();
    pump(cfg_.reply_timeout_ms, [&] { return state_ != State::awaiting_hello; });
    if (state_ == State::awaiting_start)
      pump(cfg_.reply_timeout_ms, [&] { return state_ != State::awaiting_start; });
    if (state_ == State::running) return;
    if (state_ == State::failed) throw LinkError(last_error_);
  }
  const std::string why = "dsPIC on " + device() + ": no answer to HELLO/START after " +
                          std::to_string(cfg_.attempts) + " attempts of " + std::to_string(cfg_.reply_timeout_ms) +
                          " ms (is the firmware running and the cable connected?)";
  enter_degraded(why);
  state_ = State::awaiting_hello;
  throw LinkError(why);
}

void EpuckLinkClient::start() {
  if (state_ != State::stopped) {
    connect();
    return;
  }
  for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
    std::uint8_t p[EPL_START_LEN];
    const std::uint8_t seq = send(EPL_T_START, p, epl_pack_start(p, cfg_.period_ms));
    start_seq_ = seq;
    state_ = State::awaiting_start;
    try {
      await_ack(EPL_T_START, seq, "START");
    } catch (const LinkError&) {
      state_ = State::stopped;
      connect();  // NAK not ready: the dsPIC lost the session, handshake again
      return;
    }
    if (state_ == State::running) return;
    state_ = State::stopped;
  }
  throw LinkError("dsPIC on " + device() + ": no answer to START after " + std::to_string(cfg_.attempts) + " attempts");
}

void EpuckLinkClient::stop() {
  for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
    const std::uint8_t seq = send(EPL_T_STOP, nullptr, 0);
    await_ack(EPL_T_STOP, seq, "STOP");
    if (got_ack_) {
      state_ = State::stopped;
      cmd_ = LinkCommand{};
      ircom_out_.clear();
      ++epoch_;
      return;
    }
  }
  throw LinkError("dsPIC on " + device() + ": no answer to STOP after " + std::to_string(cfg_.attempts) + " attempts");
}

void EpuckLinkClient::reset(std::uint8_t kind) {
  for (int attempt = 0; attempt < cfg_.attempts; ++attempt) {
    std::uint8_t p[EPL_RESET_LEN];
    const std::uint8_t seq = send(EPL_T_RESET, p, epl_pack_reset(p, kind));
    await_ack(EPL_T_RESET, seq, "RESET");
    if (got_ack_) {
      enter_degraded("dsPIC on " + device() + ": reset; connect() needed");
      state_ = State::idle;
      fw_known_ = false;
      return;
    }
  }
  throw LinkError("dsPIC on " + device() + ": no answer to RESET after " + std::to_string(cfg_.attempts) + " attempts");
}

bool EpuckLinkClient::shutdown() noexcept {
  try {
    if (state_ != State::running && state_ != State::stopped) return false;
    const std::uint8_t seq = send(EPL_T_STOP, nullptr, 0);
    await_ack(EPL_T_STOP, seq, "STOP");
    if (got_ack_) state_ = State::stopped;
    return got_ack_;
  } catch (...) {
    return false;
  }
}

void EpuckLinkClient::queue_ircom(std::uint8_t b) {
  if (degraded_) return;  // nothing stale is sent after recovery
  ircom_out_.push_back(b);
}

// ---------------------------------------------------------------- per step

bool EpuckLinkClient::sense(int wait_ms) {
  ++step_;
  fresh_ = false;
  ircom_in_.clear();
  try {
    pump(wait_ms, [&] { return fresh_; });
    pump(0, [] { return false; });  // whatever else is already there
    if (link_parser_pending(&rx_)) pump(cfg_.idle_flush_ms, [] { return false; });
  } catch (const LinkError& e) {
    n_.transport_errors++;
    enter_degraded(e.what());
    if (state_ == State::running) state_ = State::awaiting_hello;
    hello_step_ = step_;
  }
  if (state_ == State::running && !fresh_) {
    n_.missed_steps++;
    if (++missed_ >= cfg_.silent_steps) {
      enter_degraded("dsPIC on " + device() + ": silent, no SENSOR frame for " + std::to_string(missed_) +
                     " steps; handshaking again");
      state_ = State::awaiting_hello;
      hello_step_ = step_ - static_cast<std::uint64_t>(cfg_.hello_retry_steps);  // HELLO in this act()
    }
  }
  return fresh_;
}

void EpuckLinkClient::act() {
  try {
    if (state_ == State::running && !degraded_) {
      epl_actuator_t a{};
      a.left = cmd_.left_sps;
      a.right = cmd_.right_sps;
      a.ring_leds = cmd_.ring_leds;
      const int cycle = cfg_.listen_steps + cfg_.proximity_steps;
      bool listen = false;
      if (cfg_.listen_steps > 0) listen = cfg_.proximity_steps <= 0 || static_cast<int>(step_ % static_cast<std::uint64_t>(cycle)) < cfg_.listen_steps;
      a.flags = static_cast<std::uint8_t>((cmd_.front_led ? EPL_ACT_FRONT_LED : 0u) |
                                          (cmd_.body_led ? EPL_ACT_BODY_LED : 0u) |
                                          (listen ? EPL_ACT_IRCOM_LISTEN : 0u));
      const std::size_t n = std::min<std::size_t>(ircom_out_.size(), EPL_IRCOM_MAX);
      a.ircom_count = static_cast<std::uint8_t>(n);
      std::copy_n(ircom_out_.begin(), n, a.ircom);
      ircom_out_.erase(ircom_out_.begin(), ircom_out_.begin() + static_cast<std::ptrdiff_t>(n));
      std::uint8_t p[EPL_ACT_MAX_LEN];
      last_act_seq_ = send(EPL_T_ACTUATOR, p, epl_pack_actuator(p, &a));
      act_sent_ = true;
      n_.actuator_frames_sent++;
    } else if (state_ == State::awaiting_hello || state_ == State::awaiting_start || state_ == State::failed) {
      cmd_ = LinkCommand{};  // what the controller wrote while degraded is void too
      ircom_out_.clear();
      if (step_ - hello_step_ >= static_cast<std::uint64_t>(cfg_.hello_retry_steps)) begin_handshake();
    }
  } catch (const LinkError& e) {
    n_.transport_errors++;
    enter_degraded(e.what());
    if (state_ == State::running) state_ = State::awaiting_hello;
    hello_step_ = step_;
  }
}

}  // namespace tsswarm::lb
