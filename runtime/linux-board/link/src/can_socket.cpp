// can_socket.cpp: see can_socket.hpp.
#include "tsswarm/lb/link/can_socket.hpp"

#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "tsswarm/lb/link/link_error.hpp"

namespace tsswarm::lb {

CanSocket::CanSocket(const std::string& interface, int rx_filter_id) : name_("can " + interface) {
  if (interface.empty() || interface.size() >= IFNAMSIZ) throw LinkError("can: bad interface name '" + interface + "'");
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw_errno(name_ + ": socket(PF_CAN)");
  ifreq ifr{};
  std::strncpy(ifr.ifr_name, interface.c_str(), IFNAMSIZ - 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) < 0) {
    const int e = errno;
    ::close(fd_);
    errno = e;
    throw_errno(name_ + ": no such interface (SIOCGIFINDEX)");
  }
  if (rx_filter_id >= 0) {
    can_filter flt{};
    flt.can_id = static_cast<canid_t>(rx_filter_id);
    flt.can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
    ::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &flt, sizeof flt);
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) {
    const int e = errno;
    ::close(fd_);
    errno = e;
    throw_errno(name_ + ": bind");
  }
}

CanSocket CanSocket::adopt(int fd, std::string name) {
  if (fd < 0) throw LinkError(name + ": invalid descriptor");
  return CanSocket(fd, std::move(name));
}

CanSocket::~CanSocket() {
  if (fd_ >= 0) ::close(fd_);
}

CanSocket::CanSocket(CanSocket&& o) noexcept : fd_(o.fd_), name_(std::move(o.name_)) { o.fd_ = -1; }

void CanSocket::send(const can_frame& f) {
  for (;;) {
    const ssize_t w = ::send(fd_, &f, sizeof f, MSG_NOSIGNAL);
    if (w == static_cast<ssize_t>(sizeof f)) return;
    if (w < 0 && errno == EINTR) continue;
    if (w < 0 && (errno == EAGAIN || errno == ENOBUFS)) {
      pollfd pf{fd_, POLLOUT, 0};
      if (::poll(&pf, 1, 100) > 0) continue;
      throw LinkError(name_ + ": send timed out (bus off or queue full)");
    }
    if (w < 0) throw_errno(name_ + ": send");
    throw LinkError(name_ + ": short send");
  }
}

bool CanSocket::receive(can_frame& f, int timeout_ms) {
  pollfd pf{fd_, POLLIN, 0};
  const int p = ::poll(&pf, 1, timeout_ms < 0 ? 0 : timeout_ms);
  if (p < 0) {
    if (errno == EINTR) return false;
    throw_errno(name_ + ": poll");
  }
  if (p == 0) return false;
  if ((pf.revents & POLLIN) == 0) throw LinkError(name_ + ": device hung up");
  const ssize_t r = ::recv(fd_, &f, sizeof f, MSG_DONTWAIT);
  if (r < 0) {
    if (errno == EAGAIN || errno == EINTR) return false;
    throw_errno(name_ + ": recv");
  }
  if (r == 0) throw LinkError(name_ + ": peer closed");
  if (r != static_cast<ssize_t>(sizeof f))
    throw LinkError(name_ + ": record of " + std::to_string(r) + " bytes is not a struct can_frame");
  return true;
}

namespace {
std::string hex_id(std::uint32_t id) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%03X", static_cast<unsigned>(id));
  return b;
}
}  // namespace

CanLinkTransport::CanLinkTransport(CanSocket& bus, std::uint8_t robot_id)
    : bus_(bus),
      tx_id_(EPL_CAN_ID_TO_FIRMWARE + (robot_id & 0x7Fu)),
      rx_id_(EPL_CAN_ID_TO_HOST + (robot_id & 0x7Fu)),
      name_(bus.name() + " id " + hex_id(EPL_CAN_ID_TO_HOST + (robot_id & 0x7Fu))) {
  if (robot_id > 0x7F) throw LinkError(bus.name() + ": robot id " + std::to_string(robot_id) + " out of 0..127");
  epl_can_reasm_init(&reasm_);
}

void CanLinkTransport::write(std::span<const std::uint8_t> frame) {
  if (frame.size() < EPL_OVERHEAD || frame.size() > EPL_MAX_FRAME)
    throw LinkError(name_ + ": write of " + std::to_string(frame.size()) + " bytes is not one link frame");
  const auto len = static_cast<std::uint16_t>(frame.size());
  for (std::uint8_t i = 0; i < epl_can_fragment_count(len); ++i) {
    can_frame f{};
    f.can_id = tx_id_;
    f.can_dlc = epl_can_fragment(frame.data(), len, i, f.data);
    if (f.can_dlc == 0) throw LinkError(name_ + ": cannot fragment frame");
    bus_.send(f);
  }
}

std::size_t CanLinkTransport::read_some(std::span<std::uint8_t> buf, int timeout_ms) {
  // At most a few frames' worth of fragments per call, so a flood cannot hold
  // the caller for ever; the caller sees 0 and calls again.
  int budget = 4 * static_cast<int>(EPL_CAN_MAX_FRAGMENTS);
  int wait = timeout_ms;
  while (ready_.empty() && budget-- > 0) {
    can_frame f{};
    if (!bus_.receive(f, wait)) break;
    if ((f.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0 || (f.can_id & CAN_SFF_MASK) != rx_id_ ||
        f.can_dlc > EPL_CAN_DLC_MAX) {
      ++foreign_;
      continue;
    }
    const std::uint8_t n = epl_can_reassemble(&reasm_, f.data, f.can_dlc);
    dropped_ += static_cast<std::uint16_t>(reasm_.dropped - last_reasm_dropped_);
    last_reasm_dropped_ = reasm_.dropped;
    ready_.insert(ready_.end(), reasm_.buf, reasm_.buf + n);
  }
  std::size_t k = 0;
  while (k < buf.size() && !ready_.empty()) {
    buf[k++] = ready_.front();
    ready_.pop_front();
  }
  return k;
}

}  // namespace tsswarm::lb
