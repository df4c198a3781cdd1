// The bench / HIL bus over a UNIX-domain socket (socket_i2c_bus.hpp).
#include "tsswarm/runtime/i2c/socket_i2c_bus.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace tsswarm::runtime::i2c {
namespace {

constexpr std::size_t kReqHeader = 8;
constexpr std::size_t kRespHeader = 12;
constexpr std::size_t kMaxDetail = 1024;

void put16(std::uint8_t* p, std::size_t v) {
  p[0] = static_cast<std::uint8_t>((v >> 8) & 0xFF);
  p[1] = static_cast<std::uint8_t>(v & 0xFF);
}
std::size_t get16(const std::uint8_t* p) { return (static_cast<std::size_t>(p[0]) << 8) | p[1]; }

// Sends everything; false on error (errno set).
bool send_all(int fd, const std::uint8_t* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::send(fd, p, n, MSG_NOSIGNAL);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

enum class RecvStatus { ok, closed, timeout, error };

// Receives exactly n bytes, waiting at most timeout_ms per chunk (-1 = forever).
// `wake` (>= 0): a descriptor whose readability aborts the wait (closed).
RecvStatus recv_exact(int fd, std::uint8_t* p, std::size_t n, int timeout_ms, int wake = -1) {
  while (n > 0) {
    pollfd pf[2] = {{fd, POLLIN, 0}, {wake, POLLIN, 0}};
    const int pr = ::poll(pf, wake >= 0 ? 2 : 1, timeout_ms);
    if (pr < 0) {
      if (errno == EINTR) continue;
      return RecvStatus::error;
    }
    if (pr == 0) return RecvStatus::timeout;
    if (wake >= 0 && (pf[1].revents & POLLIN) != 0) return RecvStatus::closed;
    const ssize_t r = ::recv(fd, p, n, 0);
    if (r < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      return RecvStatus::error;
    }
    if (r == 0) return RecvStatus::closed;
    p += r;
    n -= static_cast<std::size_t>(r);
  }
  return RecvStatus::ok;
}

sockaddr_un make_addr(const std::string& path) {
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof a.sun_path)
    throw std::runtime_error("I2C socket path `" + path + "`: empty or longer than " +
                             std::to_string(sizeof a.sun_path - 1) + " characters");
  std::memcpy(a.sun_path, path.c_str(), path.size() + 1);
  return a;
}

}  // namespace

// ---------------- client ----------------

SocketI2cBus::SocketI2cBus(std::string socket_path, std::chrono::milliseconds timeout)
    : path_(std::move(socket_path)), timeout_(timeout) {
  (void)make_addr(path_);  // validates the path now
}

SocketI2cBus::~SocketI2cBus() { close_locked(); }

void SocketI2cBus::close_locked() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

I2cResult SocketI2cBus::transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) {
  if (I2cResult r = i2c_check_args(addr, tx.size(), rx.size()); !r) return r;
  std::lock_guard lock(mu_);
  const std::string where = "unix:" + path_;
  if (fd_ < 0) {
    const sockaddr_un a = make_addr(path_);
    fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) {
      const int e = errno;
      return I2cResult::failure(I2cErrc::io, where + ": socket: " + std::strerror(e), e);
    }
    if (::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0) {
      const int e = errno;
      close_locked();
      return I2cResult::failure(I2cErrc::io, where + ": connect: " + std::strerror(e), e);
    }
  }
  std::vector<std::uint8_t> req(kReqHeader + tx.size());
  req[0] = 'T';
  req[1] = 'I';
  req[2] = kSocketI2cVersion;
  req[3] = addr;
  put16(&req[4], tx.size());
  put16(&req[6], rx.size());
  std::copy(tx.begin(), tx.end(), req.begin() + kReqHeader);
  if (!send_all(fd_, req.data(), req.size())) {
    const int e = errno;
    close_locked();
    return I2cResult::failure(I2cErrc::io, where + ": send: " + std::strerror(e), e);
  }
  const int tmo = static_cast<int>(timeout_.count());
  std::uint8_t h[kRespHeader];
  RecvStatus st = recv_exact(fd_, h, sizeof h, tmo);
  auto fail_recv = [&](RecvStatus s) {
    const int e = errno;
    close_locked();  // the stream is out of step now: start afresh
    if (s == RecvStatus::timeout)
      return I2cResult::failure(I2cErrc::timeout, where + ": no answer within " + std::to_string(tmo) + " ms");
    if (s == RecvStatus::closed) return I2cResult::failure(I2cErrc::io, where + ": server closed the connection");
    return I2cResult::failure(I2cErrc::io, where + ": recv: " + std::strerror(e), e);
  };
  if (st != RecvStatus::ok) return fail_recv(st);
  const std::size_t rx_len = get16(&h[8]);
  const std::size_t detail_len = get16(&h[10]);
  const auto code = static_cast<I2cErrc>(h[3]);
  if (h[0] != 't' || h[1] != 'i' || h[2] != kSocketI2cVersion || h[3] > static_cast<std::uint8_t>(I2cErrc::io) ||
      detail_len > kMaxDetail || (code == I2cErrc::ok ? rx_len != rx.size() : rx_len != 0)) {
    close_locked();
    return I2cResult::failure(I2cErrc::io, where + ": malformed response from the server");
  }
  std::vector<std::uint8_t> body(rx_len + detail_len);
  if (!body.empty()) {
    st = recv_exact(fd_, body.data(), body.size(), tmo);
    if (st != RecvStatus::ok) return fail_recv(st);
  }
  const int err = static_cast<int>((static_cast<std::uint32_t>(h[4]) << 24) | (static_cast<std::uint32_t>(h[5]) << 16) |
                                   (static_cast<std::uint32_t>(h[6]) << 8) | h[7]);
  if (code != I2cErrc::ok) {
    std::string detail(body.begin(), body.end());
    return I2cResult::failure(code, where + ": " + detail, err);
  }
  std::copy(body.begin(), body.begin() + static_cast<std::ptrdiff_t>(rx_len), rx.begin());
  return {};
}

// ---------------- server ----------------

I2cSocketServer::I2cSocketServer(I2cBus& backend, std::string socket_path)
    : backend_(backend), path_(std::move(socket_path)) {}

I2cSocketServer::~I2cSocketServer() { stop(); }

void I2cSocketServer::start() {
  const sockaddr_un a = make_addr(path_);
  ::unlink(path_.c_str());
  listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error("I2C socket server " + path_ + ": socket: " + std::strerror(errno));
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) < 0 || ::listen(listen_fd_, 8) < 0) {
    const int e = errno;
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw std::runtime_error("I2C socket server " + path_ + ": bind/listen: " + std::strerror(e));
  }
  if (::pipe2(wake_pipe_, O_CLOEXEC) < 0) {
    const int e = errno;
    ::close(listen_fd_);
    listen_fd_ = -1;
    throw std::runtime_error("I2C socket server " + path_ + ": pipe: " + std::strerror(e));
  }
  stopping_ = false;
  acceptor_ = std::thread([this] { accept_loop(); });
}

void I2cSocketServer::stop() {
  if (listen_fd_ < 0) return;
  stopping_ = true;
  const std::uint8_t x = 1;
  (void)!::write(wake_pipe_[1], &x, 1);
  if (acceptor_.joinable()) acceptor_.join();
  {
    std::lock_guard lock(mu_);
    for (int fd : client_fds_) ::shutdown(fd, SHUT_RDWR);
  }
  for (auto& t : clients_) t.join();
  clients_.clear();
  for (int fd : client_fds_) ::close(fd);
  client_fds_.clear();
  ::close(listen_fd_);
  listen_fd_ = -1;
  ::close(wake_pipe_[0]);
  ::close(wake_pipe_[1]);
  wake_pipe_[0] = wake_pipe_[1] = -1;
  ::unlink(path_.c_str());
}

void I2cSocketServer::accept_loop() {
  while (!stopping_) {
    pollfd pf[2] = {{listen_fd_, POLLIN, 0}, {wake_pipe_[0], POLLIN, 0}};
    if (::poll(pf, 2, -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    if ((pf[1].revents & POLLIN) != 0) return;
    if ((pf[0].revents & POLLIN) == 0) continue;
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    std::lock_guard lock(mu_);
    client_fds_.push_back(fd);
    clients_.emplace_back([this, fd] { serve(fd); });
  }
}

void I2cSocketServer::serve(int fd) {
  for (;;) {
    std::uint8_t h[kReqHeader];
    if (recv_exact(fd, h, sizeof h, -1, wake_pipe_[0]) != RecvStatus::ok) return;
    const std::size_t tx_len = get16(&h[4]);
    const std::size_t rx_len = get16(&h[6]);
    if (h[0] != 'T' || h[1] != 'I' || h[2] != kSocketI2cVersion || tx_len > kI2cMaxTransferBytes ||
        rx_len > kI2cMaxTransferBytes) {
      ++malformed_;
      ::shutdown(fd, SHUT_RDWR);  // out of step: drop the client
      return;
    }
    std::vector<std::uint8_t> tx(tx_len), rx(rx_len);
    if (tx_len > 0 && recv_exact(fd, tx.data(), tx_len, 2000, wake_pipe_[0]) != RecvStatus::ok) return;
    I2cResult r = backend_.transfer(h[3], tx, rx);
    ++served_;
    std::string detail = r.ok() ? std::string() : r.detail.substr(0, kMaxDetail);
    const std::size_t out_rx = r.ok() ? rx_len : 0;
    std::vector<std::uint8_t> resp(kRespHeader + out_rx + detail.size());
    resp[0] = 't';
    resp[1] = 'i';
    resp[2] = kSocketI2cVersion;
    resp[3] = static_cast<std::uint8_t>(r.code);
    const auto e = static_cast<std::uint32_t>(r.sys_errno);
    resp[4] = static_cast<std::uint8_t>(e >> 24);
    resp[5] = static_cast<std::uint8_t>(e >> 16);
    resp[6] = static_cast<std::uint8_t>(e >> 8);
    resp[7] = static_cast<std::uint8_t>(e);
    put16(&resp[8], out_rx);
    put16(&resp[10], detail.size());
    std::copy(rx.begin(), rx.begin() + static_cast<std::ptrdiff_t>(out_rx), resp.begin() + kRespHeader);
    std::copy(detail.begin(), detail.end(), resp.begin() + static_cast<std::ptrdiff_t>(kRespHeader + out_rx));
    if (!send_all(fd, resp.data(), resp.size())) return;
  }
}

}  // namespace tsswarm::runtime::i2c
