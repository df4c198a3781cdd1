#include "tsswarm/coordinator/byte_stream.hpp"

namespace tsswarm::coordinator {

class MemoryPipe::End final : public ByteStream {
 public:
  End(std::shared_ptr<Queue> out, std::shared_ptr<Queue> in, std::string name)
      : out_(std::move(out)), in_(std::move(in)), name_(std::move(name)) {}
  void write(std::span<const std::uint8_t> bytes) override {
    {
      std::lock_guard lock(out_->m);
      out_->bytes.insert(out_->bytes.end(), bytes.begin(), bytes.end());
    }
    out_->cv.notify_all();
  }
  std::size_t read(std::span<std::uint8_t> out, std::chrono::milliseconds timeout) override {
    std::unique_lock lock(in_->m);
    if (timeout.count() > 0) in_->cv.wait_for(lock, timeout, [&] { return !in_->bytes.empty(); });
    std::size_t n = 0;
    while (n < out.size() && !in_->bytes.empty()) {
      out[n++] = in_->bytes.front();
      in_->bytes.pop_front();
    }
    return n;
  }
  std::string name() const override { return name_; }

 private:
  std::shared_ptr<Queue> out_, in_;
  std::string name_;
};

MemoryPipe::MemoryPipe()
    : ab_(std::make_shared<Queue>()),
      ba_(std::make_shared<Queue>()),
      a_(std::make_unique<End>(ab_, ba_, "memory pipe end a")),
      b_(std::make_unique<End>(ba_, ab_, "memory pipe end b")) {}

MemoryPipe::~MemoryPipe() = default;
ByteStream& MemoryPipe::a() { return *a_; }
ByteStream& MemoryPipe::b() { return *b_; }

}  // namespace tsswarm::coordinator
