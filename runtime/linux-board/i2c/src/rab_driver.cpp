// Range-and-bearing board driver (rab_driver.hpp).
#include "tsswarm/runtime/i2c/rab_driver.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

extern "C" {
#include "tsswarm/protocol/rab_i2c.h"
}

namespace tsswarm::runtime::i2c {
namespace {
constexpr std::uint16_t kAllEmitters = (1u << hal::kRabEmitterCount) - 1u;
constexpr std::uint8_t kDataBits = 32;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double rab_range_cm(double k, double raw) { return k * std::exp(kRabRangeA + kRabRangeB * raw); }

std::uint32_t RabDriver::word_from_payload(const hal::RabPayload& p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}

hal::RabPayload RabDriver::payload_from_word(std::uint32_t w) {
  return {static_cast<std::uint8_t>(w & 0xFF), static_cast<std::uint8_t>((w >> 8) & 0xFF),
          static_cast<std::uint8_t>((w >> 16) & 0xFF), static_cast<std::uint8_t>((w >> 24) & 0xFF)};
}

RabDriver::RabDriver(I2cBus& bus, const RabDriverConfig& cfg)
    : RabDriver(bus, cfg, std::make_unique<SteadyTicker>(cfg.emit_period),
                std::make_unique<SteadyTicker>(cfg.poll_period)) {}

RabDriver::RabDriver(I2cBus& bus, const RabDriverConfig& cfg, std::unique_ptr<Ticker> emit,
                     std::unique_ptr<Ticker> poll)
    : bus_(bus), cfg_(cfg), emit_ticker_(std::move(emit)), poll_ticker_(std::move(poll)) {
  if (!(cfg_.range_k > 0.0) || !std::isfinite(cfg_.range_k))
    throw std::invalid_argument("range-and-bearing driver: calibration factor k must be a positive number, got " +
                                std::to_string(cfg_.range_k));
  if (cfg_.emit_period.count() <= 0 || cfg_.poll_period.count() <= 0)
    throw std::invalid_argument("range-and-bearing driver: emit and poll periods must be positive");
  if (!emit_ticker_ || !poll_ticker_) throw std::invalid_argument("range-and-bearing driver: null ticker");
}

RabDriver::~RabDriver() { stop(); }

I2cResult RabDriver::start() {
  if (running_) return {};
  I2cResult r;
  {
    std::lock_guard b(board_mu_);
    r = init_board();
    if (r) {
      need_init_ = false;
      ++board_gen_;
    } else {
      note_error(r, "initialisation");
    }
  }
  running_ = true;
  emit_thread_ = std::thread([this] { emit_loop(); });
  poll_thread_ = std::thread([this] { poll_loop(); });
  return r;
}

void RabDriver::stop() {
  if (!running_) return;
  emit_ticker_->stop();
  poll_ticker_->stop();
  emit_thread_.join();
  poll_thread_.join();
  running_ = false;
}

// ---------------- controller side ----------------

void RabDriver::send_all(const hal::RabPayload& p) {
  staged_.data.fill(word_from_payload(p));
  staged_.mask = kAllEmitters;
  combine_ = false;
}

void RabDriver::send_on(int emitter, const hal::RabPayload& p) {
  if (emitter < 0 || emitter >= hal::kRabEmitterCount) {
    ++staged_bad_index_;
    return;
  }
  if (!combine_) {
    staged_.mask = 0;
    combine_ = true;
  }
  staged_.data[static_cast<std::size_t>(emitter)] = word_from_payload(p);
  staged_.mask = static_cast<std::uint16_t>(staged_.mask | (1u << emitter));
}

void RabDriver::silence() {
  staged_.mask = 0;
  combine_ = false;
}

void RabDriver::act() {
  std::lock_guard lock(mu_);
  published_ = staged_;
  stats_.bad_emitter_index += staged_bad_index_;
  staged_bad_index_ = 0;
  combine_ = false;
}

void RabDriver::sense() {
  std::lock_guard lock(mu_);
  step_packets_.swap(inbox_);
  inbox_.clear();
  step_raw_.swap(inbox_raw_);
  inbox_raw_.clear();
  stats_.packets += step_packets_.size();
}

bool RabDriver::degraded() const {
  std::lock_guard lock(mu_);
  return emit_failed_ || poll_failed_;
}

std::string RabDriver::last_error() const {
  std::lock_guard lock(mu_);
  return last_error_;
}

RabDriverStats RabDriver::stats() const {
  std::lock_guard lock(mu_);
  return stats_;
}

void RabDriver::note_error(const I2cResult& r, const char* what) {
  std::lock_guard lock(mu_);
  ++stats_.bus_errors;
  char a[8];
  std::snprintf(a, sizeof a, "0x%02x", static_cast<unsigned>(cfg_.address));
  last_error_ = std::string("range-and-bearing board ") + a + " on " + bus_.name() + ": " + what + ": " + r.message();
  if (what[0] == 'e') emit_failed_ = true;  // "emit ..."
  else poll_failed_ = true;
}

void RabDriver::note_ok(int which) {
  std::lock_guard lock(mu_);
  if (which == 0) emit_failed_ = false;
  else poll_failed_ = false;
}

// ---------------- board access ----------------

I2cResult RabDriver::init_board() {
  if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_DATA_LENGTH, kDataBits); !r) return r;
  if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_TX_POWER, cfg_.tx_power); !r) return r;
  if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_CALC_MODE, RAB_CALC_ON_BOARD); !r) return r;
  return i2c_write_reg(bus_, cfg_.address, RAB_REG_STATUS, 0);  // clear the counters
}

I2cResult RabDriver::load_aux(std::uint32_t aux24) {
  const auto hi = static_cast<std::uint8_t>((aux24 >> 16) & 0xFF);
  const std::array<std::uint8_t, 2> lo{static_cast<std::uint8_t>((aux24 >> 8) & 0xFF),
                                       static_cast<std::uint8_t>(aux24 & 0xFF)};
  aux_known_ = false;
  if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_AUX_LOAD, hi); !r) return r;
  if (I2cResult r = i2c_write_regs(bus_, cfg_.address, RAB_REG_AUX_SHIFT1, lo); !r) return r;  // 19, 20
  aux_ = aux24;
  aux_known_ = true;
  return {};
}

void RabDriver::emit_loop() {
  while (emit_ticker_->wait_next()) (void)emit_tick();
}

void RabDriver::poll_loop() {
  while (poll_ticker_->wait_next()) (void)poll_tick();
}

bool RabDriver::emit_tick() {
  EmitState st;
  {
    std::lock_guard lock(mu_);
    st = published_;
    ++stats_.emit_ticks;
  }
  std::lock_guard board(board_mu_);
  if (need_init_) return false;  // the receiver thread re-initialises the board first
  const std::uint32_t gen = board_gen_.load();
  if (gen != seen_gen_) {  // the board was (re)initialised: it holds nothing of ours
    seen_gen_ = gen;
    aux_known_ = false;
    stored_known_ = false;
  }
  if (st.mask == 0) {
    note_ok(0);
    return true;  // silent: no frame requested, the emitters stay off
  }
  bool uniform = st.mask == kAllEmitters;
  for (std::size_t e = 1; uniform && e < st.data.size(); ++e) uniform = st.data[e] == st.data[0];

  if (uniform) {
    const std::uint32_t w = st.data[0];
    if (!aux_known_ || aux_ != (w >> 8)) {
      if (I2cResult r = load_aux(w >> 8); !r) {
        note_error(r, "emit: loading the data");
        return false;
      }
    }
    if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_SEND_ALL, static_cast<std::uint8_t>(w & 0xFF)); !r) {
      aux_known_ = false;
      note_error(r, "emit: send on all emitters");
      return false;
    }
  } else {
    if (!stored_known_ || (stored_mask_ & ~st.mask) != 0) {
      // Forget the stored data of every emitter: a store with another data
      // length makes the firmware drop the older ones (rab_tx_store).
      stored_known_ = false;
      const std::array<std::uint8_t, 1> zero{0};
      I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_DATA_LENGTH, 24);
      if (r) r = i2c_write_regs(bus_, cfg_.address, RAB_REG_STORE_EMITTER0, zero);
      if (r) r = i2c_write_reg(bus_, cfg_.address, RAB_REG_DATA_LENGTH, kDataBits);
      if (!r) {
        need_init_ = true;  // the data length may be left at 24: re-initialise
        note_error(r, "emit: clearing the stored data");
        return false;
      }
      stored_mask_ = 0;
      stored_known_ = true;
    }
    std::uint16_t todo = 0;
    for (int e = 0; e < hal::kRabEmitterCount; ++e) {
      const auto ue = static_cast<std::size_t>(e);
      if (((st.mask >> e) & 1u) != 0 && (((stored_mask_ >> e) & 1u) == 0 || stored_[ue] != st.data[ue]))
        todo = static_cast<std::uint16_t>(todo | (1u << e));
    }
    while (todo != 0) {
      // The emitters whose data shares the upper 24 bits of the first one to do.
      int first = 0;
      while (((todo >> first) & 1u) == 0) ++first;
      const std::uint32_t aux = st.data[static_cast<std::size_t>(first)] >> 8;
      if (!aux_known_ || aux_ != aux) {
        if (I2cResult r = load_aux(aux); !r) {
          stored_known_ = false;
          note_error(r, "emit: loading per-emitter data");
          return false;
        }
      }
      int e = first;
      while (e < hal::kRabEmitterCount) {
        const auto ue = static_cast<std::size_t>(e);
        if (((todo >> e) & 1u) == 0 || (st.data[ue] >> 8) != aux) {
          ++e;
          continue;
        }
        std::vector<std::uint8_t> run;  // consecutive emitters, one transaction
        int end = e;
        while (end < hal::kRabEmitterCount && ((todo >> end) & 1u) != 0 &&
               (st.data[static_cast<std::size_t>(end)] >> 8) == aux) {
          run.push_back(static_cast<std::uint8_t>(st.data[static_cast<std::size_t>(end)] & 0xFF));
          ++end;
        }
        if (I2cResult r = i2c_write_regs(bus_, cfg_.address, static_cast<std::uint8_t>(e), run); !r) {
          stored_known_ = false;
          note_error(r, "emit: storing per-emitter data");
          return false;
        }
        for (int k = e; k < end; ++k) {
          stored_[static_cast<std::size_t>(k)] = st.data[static_cast<std::size_t>(k)];
          stored_mask_ = static_cast<std::uint16_t>(stored_mask_ | (1u << k));
          todo = static_cast<std::uint16_t>(todo & ~(1u << k));
        }
        e = end;
      }
    }
    if (I2cResult r = i2c_write_reg(bus_, cfg_.address, RAB_REG_SEND_STORED, 0); !r) {
      note_error(r, "emit: send stored data");
      return false;
    }
  }
  {
    std::lock_guard lock(mu_);
    ++stats_.sends;
  }
  note_ok(0);
  return true;
}

bool RabDriver::poll_tick() {
  {
    std::lock_guard lock(mu_);
    ++stats_.poll_ticks;
  }
  std::lock_guard board(board_mu_);
  if (need_init_) {
    if (I2cResult r = init_board(); !r) {
      note_error(r, "poll: initialisation");
      return false;
    }
    need_init_ = false;
    ++board_gen_;
  }
  std::array<std::uint8_t, RAB_I2C_STATUS_LEN> s{};
  if (I2cResult r = i2c_read_regs(bus_, cfg_.address, RAB_REG_STATUS, s); !r) {
    note_error(r, "poll: status");
    return false;
  }
  if (s[RAB_REG_DATA_LENGTH_RB - RAB_I2C_STATUS_FIRST] != kDataBits ||
      s[RAB_REG_FW_MAJOR - RAB_I2C_STATUS_FIRST] == 0) {
    // Boot configuration again (power cycle, brown-out): re-initialise; the
    // FIFO may hold messages decoded with the boot data length: drop them.
    {
      std::lock_guard lock(mu_);
      ++stats_.board_resets;
    }
    if (I2cResult r = init_board(); !r) {
      need_init_ = true;
      note_error(r, "poll: re-initialisation after a board reset");
      return false;
    }
    ++board_gen_;
    note_ok(1);
    return true;
  }
  const unsigned count = s[0] & RAB_STATUS_FIFO_COUNT_MASK;
  const std::uint16_t lost = rab_i2c_get_be16(&s[RAB_REG_OVERFLOW_MSB - RAB_I2C_STATUS_FIRST]);
  std::vector<hal::RabPacket> got;
  std::vector<std::uint16_t> got_raw;
  std::uint64_t rejected = 0;
  bool failed = false;
  for (unsigned i = 0; i < count; ++i) {
    std::array<std::uint8_t, RAB_I2C_MSG_BLOCK_LEN> blk{};
    if (I2cResult r = i2c_read_regs(bus_, cfg_.address, RAB_REG_POP, blk); !r) {
      note_error(r, "poll: message block");
      failed = true;
      break;
    }
    rab_i2c_message_t m;
    if (!rab_i2c_decode_block(blk.data(), &m)) {
      if (blk[RAB_REG_POP] != 0) ++rejected;  // neither 0 nor 1
      break;
    }
    if (m.sensor >= hal::kRabEmitterCount || m.range_raw > 4096 || m.bearing_e4 > 31416 || m.bearing_e4 < -31416) {
      ++rejected;
      continue;
    }
    hal::RabPacket p{};
    p.data = payload_from_word(m.data);
    p.range_cm = rab_range_cm(cfg_.range_k, m.range_raw);
    double b = m.bearing_e4 * 1e-4;
    if (b <= -kPi) b += 2.0 * kPi;  // -31416e-4 is -pi: (-pi, pi]
    if (b > kPi) b -= 2.0 * kPi;
    p.bearing_rad = b;
    got.push_back(p);
    got_raw.push_back(m.range_raw);
  }
  {
    std::lock_guard lock(mu_);
    stats_.rejected_blocks += rejected;
    stats_.board_lost = lost;
    for (std::size_t i = 0; i < got.size(); ++i) {
      if (inbox_.size() >= cfg_.max_buffered_packets) {
        ++stats_.dropped_packets;
        continue;
      }
      inbox_.push_back(got[i]);
      inbox_raw_.push_back(got_raw[i]);
    }
  }
  if (failed) return false;
  note_ok(1);
  return true;
}

}  // namespace tsswarm::runtime::i2c
