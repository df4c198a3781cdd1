#include "tsswarm/runtime/robot/log.hpp"

namespace tsswarm::runtime::robot {

void Log::write(LogLevel level, const std::string& m) {
  const char* tag = level == LogLevel::info ? "info" : level == LogLevel::warn ? "warn" : "error";
  std::lock_guard<std::mutex> lock(mu_);
  if (level != LogLevel::info) ++warnings_;
  out_ << "tsswarm-robot[" << tag << "] step " << step_ << ": " << m << '\n';
  out_.flush();
}

}  // namespace tsswarm::runtime::robot
