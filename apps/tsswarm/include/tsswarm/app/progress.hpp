#pragma once
// The progress line on stderr during a run: simulated time / total, percent,
// real-time factor and ETA. On a terminal one line is redrawn ('\r') a few
// times a second; otherwise (a log file) plain lines are written at every 10%,
// and only for a run that takes (or is on course to take) more than a few
// seconds of wall time.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace tsswarm::app {

// A duration as H:MM:SS, "?" for a negative or non-finite one.
std::string hms(double s);

// "t = 123.4 / 600.0 s   20.6%   x1234 real time   ETA 0:00:03"
std::string progress_line(double sim_s, double total_s, double wall_s);

class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  // Nothing is written when `enabled` is false (--quiet).
  Progress(std::ostream& out, std::uint64_t total_steps, double step_s, bool enabled, bool tty);
  // After each step; cheap when nothing is due.
  void update(std::uint64_t steps_done);
  // At the end: completes the line on a terminal.
  void finish(std::uint64_t steps_done);

  static constexpr double kQuietStartS = 3.0;    // non-terminal: silent for runs shorter than this
  static constexpr double kRedrawPeriodS = 0.25;  // terminal: redraw at most this often

 private:
  double wall_s() const;
  void print(std::uint64_t steps_done);
  std::ostream& out_;
  std::uint64_t total_;
  double step_s_;
  bool enabled_, tty_;
  Clock::time_point start_, last_;
  int next_tenth_ = 1;
  bool shown_ = false;
};

}  // namespace tsswarm::app
