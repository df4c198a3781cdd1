#pragma once
// The bench / hardware-in-the-loop I2C bus: transfers forwarded over a
// UNIX-domain stream socket to a server that owns the real bus (or, for tests
// and the end-to-end run under qemu-arm, the register models of FakeI2cBus).
// Selected by the bus spec "unix:/path/to.sock" (open_i2c_bus()).
//
// Wire protocol (docs/runtime/i2c.md), all integers big-endian, one request
// then one response per transfer on a connection:
//   request : 'T' 'I' version(=1) addr  tx_len:u16 rx_len:u16  tx[tx_len]
//   response: 't' 'i' version(=1) code(I2cErrc) errno:i32 rx_len:u16 detail_len:u16
//             rx[rx_len] detail[detail_len]
// rx_len in the response equals the request's on success and is 0 on failure.
// tx_len, rx_len <= kI2cMaxTransferBytes; detail_len <= 1024.
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>
#include <atomic>

#include "tsswarm/runtime/i2c/i2c_bus.hpp"

namespace tsswarm::runtime::i2c {

inline constexpr std::uint8_t kSocketI2cVersion = 1;

// Client. Connects on the first transfer and again after any failure of the
// connection (so it recovers when the server restarts). Every transfer waits
// at most `timeout` for the server's answer (-> I2cErrc::timeout).
class SocketI2cBus final : public I2cBus {
 public:
  explicit SocketI2cBus(std::string socket_path,
                        std::chrono::milliseconds timeout = std::chrono::milliseconds(1000));
  ~SocketI2cBus() override;
  SocketI2cBus(const SocketI2cBus&) = delete;
  SocketI2cBus& operator=(const SocketI2cBus&) = delete;

  I2cResult transfer(std::uint8_t addr, std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override;
  std::string name() const override { return "unix:" + path_; }

 private:
  void close_locked();
  std::string path_;
  std::chrono::milliseconds timeout_;
  std::mutex mu_;
  int fd_ = -1;
};

// Server: listens on `socket_path` (an existing socket file is replaced) and
// forwards every request to `backend` (which must outlive the server). Any
// number of clients, one thread each. start() throws std::runtime_error
// naming the path when the socket cannot be created.
class I2cSocketServer {
 public:
  I2cSocketServer(I2cBus& backend, std::string socket_path);
  ~I2cSocketServer();  // stop()
  I2cSocketServer(const I2cSocketServer&) = delete;
  I2cSocketServer& operator=(const I2cSocketServer&) = delete;

  void start();
  void stop();  // closes the listening socket and every connection, joins, unlinks the path
  const std::string& path() const { return path_; }
  std::uint64_t requests_served() const { return served_.load(); }
  std::uint64_t malformed_requests() const { return malformed_.load(); }

 private:
  void accept_loop();
  void serve(int fd);
  I2cBus& backend_;
  std::string path_;
  int listen_fd_ = -1;
  int wake_pipe_[2] = {-1, -1};
  std::thread acceptor_;
  std::mutex mu_;
  std::vector<std::thread> clients_;
  std::vector<int> client_fds_;
  std::atomic<bool> stopping_{false};
  std::atomic<std::uint64_t> served_{0};
  std::atomic<std::uint64_t> malformed_{0};
};

}  // namespace tsswarm::runtime::i2c
