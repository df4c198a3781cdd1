#pragma once
// ByteTransport: the one primitive the dsPIC link client needs from a bus, a
// byte stream with bounded waits. SerialPort (termios) implements it
// directly; CanLinkTransport implements it on top of a CanSocket (whose own
// primitive is one struct can_frame at a time).
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace tsswarm::lb {

class ByteTransport {
 public:
  virtual ~ByteTransport() = default;
  // Sends every byte. The link client passes exactly one whole link frame per
  // call (CanLinkTransport relies on it). Throws LinkError naming the device.
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // Waits at most timeout_ms (0 = do not wait) for bytes and returns how many
  // were stored in buf (0 = nothing arrived in time). Throws LinkError on a
  // device error or hang-up.
  virtual std::size_t read_some(std::span<std::uint8_t> buf, int timeout_ms) = 0;
  // The device, for messages ("serial /dev/ttyS0", "can can0 id 0x180").
  virtual const std::string& name() const = 0;
};

}  // namespace tsswarm::lb
