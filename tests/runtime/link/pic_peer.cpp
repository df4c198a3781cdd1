// pic_peer.cpp: see pic_peer.hpp.
#include "pic_peer.hpp"

#include <fcntl.h>
#include <linux/can.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace tsswarm::lb::test {
namespace {

std::runtime_error sys_error(const std::string& what) {
  return std::runtime_error("pic peer: " + what + ": " + std::strerror(errno));
}

std::uint32_t monotonic_ms() {
  using namespace std::chrono;
  return static_cast<std::uint32_t>(
      duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count() & 0xFFFFFFFFu);
}

constexpr std::uint32_t kCanToFirmware = EPL_CAN_ID_TO_FIRMWARE;
constexpr std::uint32_t kCanToHost = EPL_CAN_ID_TO_HOST;

}  // namespace

PicPeer::PicPeer(PicPeerConfig cfg) : cfg_(std::move(cfg)) {
  if (cfg_.can) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0, sv) != 0) throw sys_error("socketpair");
    fd_ = sv[0];
    client_can_fd_ = sv[1];
  } else {
    fd_ = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (fd_ < 0) throw sys_error("posix_openpt");
    char name[128];
    if (grantpt(fd_) != 0 || unlockpt(fd_) != 0 || ptsname_r(fd_, name, sizeof name) != 0) {
      const auto e = sys_error("grantpt/unlockpt/ptsname");
      ::close(fd_);
      throw e;
    }
    path_ = name;
    // Hold the slave open: the pty keeps its raw settings and the master
    // never sees a hang-up while the client reconnects.
    slave_fd_ = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (slave_fd_ < 0) throw sys_error("open " + path_);
    termios t{};
    if (tcgetattr(slave_fd_, &t) != 0) throw sys_error("tcgetattr " + path_);
    cfmakeraw(&t);
    cfsetispeed(&t, B115200);
    cfsetospeed(&t, B115200);
    if (tcsetattr(slave_fd_, TCSANOW, &t) != 0) throw sys_error("tcsetattr " + path_);
  }
  const int fl = fcntl(fd_, F_GETFL);
  fcntl(fd_, F_SETFL, fl | O_NONBLOCK);
  if (pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) throw sys_error("pipe");
  epl_can_reasm_init(&reasm_);
  control_init(&c_, cfg_.build_id);
  link_tx_init(&tx_);
  for (std::size_t i = 0; i < EPL_PROX_COUNT; ++i) {
    inputs_.ambient[i] = 3000;
    inputs_.lit[i] = 3000;
  }
  th_ = std::thread([this] { run(); });
}

PicPeer::~PicPeer() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    quit_ = true;
  }
  const char b = 'q';
  (void)!::write(wake_[1], &b, 1);
  if (th_.joinable()) th_.join();
  for (int fd : {fd_, slave_fd_, client_can_fd_, wake_[0], wake_[1]})
    if (fd >= 0) ::close(fd);
}

int PicPeer::take_can_fd() {
  const int fd = client_can_fd_;
  client_can_fd_ = -1;
  return fd;
}

std::uint32_t PicPeer::now_ms() const { return cfg_.clock_ms ? cfg_.clock_ms() : monotonic_ms(); }

void PicPeer::set_inputs(const PicPeerInputs& in) {
  std::lock_guard<std::mutex> lk(mu_);
  inputs_ = in;
}

void PicPeer::set_reflected(const std::array<std::uint16_t, EPL_PROX_COUNT>& reflected) {
  std::lock_guard<std::mutex> lk(mu_);
  for (std::size_t i = 0; i < EPL_PROX_COUNT; ++i) {
    inputs_.ambient[i] = 3000;
    inputs_.lit[i] = static_cast<std::uint16_t>(reflected[i] >= 3000 ? 0 : 3000 - reflected[i]);
  }
}

void PicPeer::push_ircom_received(std::uint8_t b) {
  std::lock_guard<std::mutex> lk(mu_);
  pending_ircom_rx_.push_back(b);
}

PicPeerState PicPeer::state() const {
  std::lock_guard<std::mutex> lk(mu_);
  return st_;
}

bool PicPeer::wait_until(const std::function<bool(const PicPeerState&)>& pred, int timeout_ms) const {
  std::unique_lock<std::mutex> lk(mu_);
  return cv_.wait_for(lk, std::chrono::milliseconds(timeout_ms), [&] { return pred(st_); });
}

void PicPeer::inject_to_host(std::vector<std::uint8_t> garbage) {
  std::lock_guard<std::mutex> lk(mu_);
  pending_garbage_.insert(pending_garbage_.end(), garbage.begin(), garbage.end());
}

void PicPeer::corrupt_next_frames_to_host(int n, std::uint8_t offset, std::uint8_t mask) {
  std::lock_guard<std::mutex> lk(mu_);
  corrupt_frames_ = n;
  corrupt_offset_ = offset;
  corrupt_mask_ = mask;
}

void PicPeer::corrupt_next_bytes_from_host(int n, std::uint8_t mask, int skip) {
  std::lock_guard<std::mutex> lk(mu_);
  corrupt_in_ = n;
  corrupt_skip_ = skip;
  corrupt_in_mask_ = mask;
}

void PicPeer::set_silent(bool silent) {
  std::lock_guard<std::mutex> lk(mu_);
  silent_ = silent;
}

void PicPeer::restart() {
  std::lock_guard<std::mutex> lk(mu_);
  restart_requested_ = true;
}

void PicPeer::set_hello_version(std::uint8_t version) {
  std::lock_guard<std::mutex> lk(mu_);
  hello_version_ = version;
}

void PicPeer::write_raw(const std::uint8_t* p, std::size_t n) {
  // Like a UART into a full receiver: what does not fit within ~20 ms is lost.
  while (n > 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w > 0) {
      p += w;
      n -= static_cast<std::size_t>(w);
      continue;
    }
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && errno == EAGAIN) {
      pollfd pf{fd_, POLLOUT, 0};
      if (poll(&pf, 1, 20) > 0) continue;
    }
    return;
  }
}

void PicPeer::write_frame_bytes(std::vector<std::uint8_t> bytes) {
  if (!pending_garbage_.empty()) {
    if (cfg_.can) {
      // Garbage on CAN: stray fragments with the host's id.
      for (std::size_t i = 0; i < pending_garbage_.size(); i += EPL_CAN_DLC_MAX) {
        can_frame f{};
        f.can_id = kCanToHost + cfg_.can_robot_id;
        f.can_dlc = static_cast<std::uint8_t>(std::min<std::size_t>(EPL_CAN_DLC_MAX, pending_garbage_.size() - i));
        std::memcpy(f.data, &pending_garbage_[i], f.can_dlc);
        write_raw(reinterpret_cast<const std::uint8_t*>(&f), sizeof f);
      }
    } else {
      write_raw(pending_garbage_.data(), pending_garbage_.size());
    }
    pending_garbage_.clear();
  }
  if (bytes.empty()) return;
  if (!cfg_.can) {
    write_raw(bytes.data(), bytes.size());
    return;
  }
  const auto len = static_cast<std::uint16_t>(bytes.size());
  for (std::uint8_t i = 0; i < epl_can_fragment_count(len); ++i) {
    can_frame f{};
    f.can_id = kCanToHost + cfg_.can_robot_id;
    f.can_dlc = epl_can_fragment(bytes.data(), len, i, f.data);
    if (f.can_dlc == 0) return;
    write_raw(reinterpret_cast<const std::uint8_t*>(&f), sizeof f);
  }
}

// Splits the writer's buffer into its frames (it holds only whole frames),
// applies the faults and sends them.
void PicPeer::send_tx() {
  std::size_t off = 0;
  while (off + EPL_OVERHEAD <= tx_.len) {
    const std::size_t flen = EPL_FRAME_LEN(tx_.buf[off + EPL_OFF_LEN]);
    if (off + flen > tx_.len) break;
    std::vector<std::uint8_t> f(tx_.buf + off, tx_.buf + off + flen);
    off += flen;
    if (f[EPL_OFF_TYPE] == EPL_T_SENSOR) st_.sensor_frames++;
    if (hello_version_ != 0 && f[EPL_OFF_TYPE] == EPL_T_HELLO) {
      std::uint8_t payload[EPL_MAX_PAYLOAD];
      const std::uint8_t n = f[EPL_OFF_LEN];
      std::memcpy(payload, &f[EPL_OFF_PAYLOAD], n);
      payload[EPL_HELLO_OFF_VERSION] = hello_version_;
      f.resize(EPL_MAX_FRAME);
      f.resize(epl_frame_encode(f.data(), f.size(), EPL_T_HELLO, f[EPL_OFF_SEQ], payload, n));
    }
    if (corrupt_frames_ > 0) {
      --corrupt_frames_;
      f[std::min<std::size_t>(corrupt_offset_, f.size() - 1)] ^= corrupt_mask_;
    }
    write_frame_bytes(std::move(f));
  }
  link_tx_clear(&tx_);
  if (!pending_garbage_.empty()) write_frame_bytes({});
}

// After one byte (or one reassembled CAN frame): what the firmware did with
// the frame it may have delivered.
void PicPeer::note_frame(std::uint16_t frames_before) {
  if (c_.rx.stats.frames == frames_before) return;
  const link_frame_t& f = c_.rx.frame;
  if (f.type == EPL_T_HELLO) st_.hellos_in++;
  if (f.type == EPL_T_ACTUATOR && c_.started && c_.act_seq == f.seq) {
    st_.actuator_frames++;
    st_.last_actuator_seq = f.seq;
  }
}

void PicPeer::read_input(std::uint32_t now) {
  std::uint8_t buf[512];
  for (;;) {
    const ssize_t r = ::read(fd_, buf, sizeof buf);
    if (r <= 0) return;  // EAGAIN (nothing more), or the client side is gone
    if (silent_) continue;
    if (cfg_.can) {
      if (static_cast<std::size_t>(r) != sizeof(can_frame)) continue;
      can_frame f;
      std::memcpy(&f, buf, sizeof f);
      if ((f.can_id & CAN_SFF_MASK) != kCanToFirmware + cfg_.can_robot_id) continue;
      st_.bytes_in += f.can_dlc;
      const std::uint8_t n = epl_can_reassemble(&reasm_, f.data, f.can_dlc);
      if (n > 0) {
        for (std::uint8_t i = 0; i < n && corrupt_in_ > 0; ++i) {
          if (corrupt_skip_ > 0) {
            --corrupt_skip_;
            continue;
          }
          reasm_.buf[i] ^= corrupt_in_mask_;
          --corrupt_in_;
        }
        const std::uint16_t before = c_.rx.stats.frames;
        control_rx(&c_, reasm_.buf, n, now, &tx_);
        note_frame(before);
      }
      continue;
    }
    st_.bytes_in += static_cast<std::uint64_t>(r);
    for (ssize_t i = 0; i < r; ++i) {
      if (corrupt_in_ > 0) {
        if (corrupt_skip_ > 0) {
          --corrupt_skip_;
        } else {
          buf[i] ^= corrupt_in_mask_;
          --corrupt_in_;
        }
      }
      const std::uint16_t before = c_.rx.stats.frames;
      control_rx(&c_, &buf[i], 1, now, &tx_);
      note_frame(before);
    }
  }
}

void PicPeer::serve_once(std::uint32_t now) {
  if (restart_requested_) {
    restart_requested_ = false;
    control_init(&c_, cfg_.build_id);
    link_tx_clear(&tx_);
    epl_can_reasm_init(&reasm_);
    st_.restarts++;
    if (!silent_) control_announce(&c_, &tx_);
  }
  if (!silent_) {
    for (std::uint8_t b : pending_ircom_rx_) control_ircom_received(&c_, b);
    pending_ircom_rx_.clear();
  }
  control_sensors_t s{};
  for (std::size_t i = 0; i < EPL_PROX_COUNT; ++i) {
    s.prox_ambient[i] = inputs_.ambient[i];
    s.prox_lit[i] = inputs_.lit[i];
  }
  s.prox_valid = !c_.out.ircom_listen;
  for (std::size_t i = 0; i < EPL_MIC_COUNT; ++i) s.mic[i] = inputs_.mic[i];
  for (std::size_t i = 0; i < EPL_ACCEL_COUNT; ++i) s.accel[i] = inputs_.accel[i];
  s.battery_low = inputs_.battery_low;
  control_step(&c_, now, &s, &tx_);
  std::uint8_t b;
  while (control_take_ircom_tx(&c_, &b)) st_.ircom_sent.push_back(b);
  std::uint16_t hz, ms;
  while (control_take_tone(&c_, &hz, &ms)) {
  }
  if (silent_) link_tx_clear(&tx_);
  send_tx();
}

void PicPeer::run() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (cfg_.announce_at_boot) {
      control_announce(&c_, &tx_);
      send_tx();
    }
  }
  for (;;) {
    pollfd pf[2] = {{fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    (void)poll(pf, 2, 2);
    std::lock_guard<std::mutex> lk(mu_);
    if (quit_) return;
    const std::uint32_t now = now_ms();
    if ((pf[1].revents & POLLIN) != 0) {
      char drop[16];
      while (::read(wake_[0], drop, sizeof drop) > 0) {
      }
    }
    read_input(now);
    serve_once(now);
    st_.out = c_.out;
    st_.hello_ok = c_.hello_ok;
    st_.started = c_.started;
    st_.period_ms = c_.period_ms;
    st_.watchdog_ms = c_.wd.timeout_ms;
    st_.rx_stats = c_.rx.stats;
    cv_.notify_all();
  }
}

}  // namespace tsswarm::lb::test
