#pragma once
// The runtime's log: one line per event on a stream (stderr on the robot, so
// the deploy script's nohup redirection collects it), "tsswarm-robot[LEVEL]
// step N: message". Thread-safe (device threads may log).
#include <cstdint>
#include <mutex>
#include <ostream>
#include <string>

namespace tsswarm::runtime::robot {

enum class LogLevel { info, warn, error };

class Log {
 public:
  explicit Log(std::ostream& out) : out_(out) {}
  // The step number printed on the following lines (set by the loop).
  void set_step(std::uint64_t s) { step_ = s; }
  void info(const std::string& m) { write(LogLevel::info, m); }
  void warn(const std::string& m) { write(LogLevel::warn, m); }
  void error(const std::string& m) { write(LogLevel::error, m); }
  void write(LogLevel level, const std::string& m);
  std::uint64_t warnings() const { return warnings_; }

 private:
  std::ostream& out_;
  std::mutex mu_;
  std::uint64_t step_ = 0;
  std::uint64_t warnings_ = 0;
};

}  // namespace tsswarm::runtime::robot
