#pragma once
// CanSocket: SocketCAN raw socket, one struct can_frame per transfer (the CAN
// bus primitive). CanLinkTransport: the dsPIC link's byte stream over CAN,
// cut into fragments as epuck_link_can.h defines (the link CRC still checks
// every frame end to end after reassembly).
//
// Tests (this kernel has no vcan) use CanSocket::adopt() on one end of an
// AF_UNIX SOCK_SEQPACKET socketpair that carries struct can_frame records.
#include <linux/can.h>

#include <cstdint>
#include <deque>
#include <string>

#include "tsswarm/lb/link/byte_transport.hpp"
#include "tsswarm/protocol/epuck_link_can.h"

namespace tsswarm::lb {

class CanSocket {
 public:
  // Opens a CAN_RAW socket bound to `interface` (e.g. "can0"); when
  // rx_filter_id >= 0 the kernel delivers only standard frames of that id.
  explicit CanSocket(const std::string& interface, int rx_filter_id = -1);
  // Takes ownership of an already connected descriptor that carries whole
  // struct can_frame records (a socketpair in tests).
  static CanSocket adopt(int fd, std::string name);
  ~CanSocket();
  CanSocket(CanSocket&& o) noexcept;
  CanSocket& operator=(CanSocket&&) = delete;
  CanSocket(const CanSocket&) = delete;
  CanSocket& operator=(const CanSocket&) = delete;

  void send(const can_frame& f);
  // Waits at most timeout_ms for one frame; false on timeout. LinkError on a
  // device error, hang-up or a record that is not a whole can_frame.
  bool receive(can_frame& f, int timeout_ms);
  const std::string& name() const { return name_; }

 private:
  CanSocket(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  int fd_ = -1;
  std::string name_;
};

struct CanLinkConfig {
  std::string interface = "can0";
  std::uint8_t robot_id = 0;  // 0..127: ids 0x100 + id (to dsPIC), 0x180 + id (to host)
};

class CanLinkTransport final : public ByteTransport {
 public:
  // `bus` must outlive the transport.
  CanLinkTransport(CanSocket& bus, std::uint8_t robot_id);
  // write(): exactly one whole link frame (6..86 bytes) per call.
  void write(std::span<const std::uint8_t> frame) override;
  std::size_t read_some(std::span<std::uint8_t> buf, int timeout_ms) override;
  const std::string& name() const override { return name_; }

  std::uint32_t tx_id() const { return tx_id_; }
  std::uint32_t rx_id() const { return rx_id_; }
  // Fragments of other ids, extended/RTR/error frames: ignored and counted.
  std::uint64_t foreign_frames() const { return foreign_; }
  // Partial frames given up by the reassembler (lost or foreign fragments).
  std::uint64_t dropped_partials() const { return dropped_; }

 private:
  CanSocket& bus_;
  std::uint32_t tx_id_;
  std::uint32_t rx_id_;
  std::string name_;
  epl_can_reasm_t reasm_{};
  std::deque<std::uint8_t> ready_;  // reassembled bytes not yet read
  std::uint64_t foreign_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint16_t last_reasm_dropped_ = 0;
};

}  // namespace tsswarm::lb
