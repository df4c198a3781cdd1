#pragma once
// The coordinator's link to its XBee: a byte stream. SerialPort (a real
// serial device or a pseudo-terminal) implements it, and so does MemoryPipe,
// an in-memory pair of ends for tests.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <condition_variable>
#include <span>
#include <stdexcept>
#include <string>

namespace tsswarm::coordinator {

// A device that failed (cannot open, hang-up, I/O error); the message names it.
struct DeviceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteStream {
 public:
  virtual ~ByteStream() = default;
  // Writes all of `bytes` (throws DeviceError on failure or a stuck device).
  virtual void write(std::span<const std::uint8_t> bytes) = 0;
  // Reads up to out.size() bytes, waiting at most `timeout` for the first
  // one; returns how many were read (0: nothing came in time).
  virtual std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) = 0;
  // The device's name for messages ("/dev/ttyUSB0").
  virtual std::string name() const = 0;
};

// Two connected in-memory ends: what one writes the other reads. Thread safe.
class MemoryPipe {
 public:
  MemoryPipe();
  ~MemoryPipe();
  ByteStream& a();
  ByteStream& b();

 private:
  struct Queue {
    std::mutex m;
    std::condition_variable cv;
    std::deque<std::uint8_t> bytes;
  };
  class End;
  std::shared_ptr<Queue> ab_, ba_;
  std::unique_ptr<End> a_, b_;
};

}  // namespace tsswarm::coordinator
