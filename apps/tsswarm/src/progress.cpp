#include "tsswarm/app/progress.hpp"

#include <cmath>
#include <cstdio>

namespace tsswarm::app {

std::string hms(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long long>(std::llround(s));
  char buf[48];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

std::string progress_line(double sim_s, double total_s, double wall_s) {
  const double pct = total_s > 0 ? 100.0 * sim_s / total_s : 100.0;
  char rtf[32] = "x? real time";
  if (wall_s > 0 && sim_s > 0) std::snprintf(rtf, sizeof rtf, "x%.0f real time", sim_s / wall_s);
  const double eta = sim_s > 0 ? wall_s * (total_s - sim_s) / sim_s : -1.0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "t = %.1f / %.1f s  %5.1f%%  %s  ETA %s", sim_s, total_s, pct, rtf,
                hms(eta).c_str());
  return buf;
}

Progress::Progress(std::ostream& out, std::uint64_t total_steps, double step_s, bool enabled, bool tty)
    : out_(out), total_(total_steps), step_s_(step_s), enabled_(enabled), tty_(tty), start_(Clock::now()),
      last_(start_) {}

double Progress::wall_s() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void Progress::print(std::uint64_t steps_done) {
  const std::string line = progress_line(static_cast<double>(steps_done) * step_s_,
                                         static_cast<double>(total_) * step_s_, wall_s());
  if (tty_) out_ << "\r" << line << "\x1b[K" << std::flush;
  else out_ << line << "\n" << std::flush;
  shown_ = true;
}

void Progress::update(std::uint64_t steps_done) {
  if (!enabled_ || total_ == 0) return;
  const auto now = Clock::now();
  if (tty_) {
    if (std::chrono::duration<double>(now - last_).count() < kRedrawPeriodS) return;
    last_ = now;
    print(steps_done);
    return;
  }
  // Plain lines at each 10% once the run has been going a while.
  const int tenth = static_cast<int>(10 * steps_done / total_);
  if (tenth < next_tenth_) return;
  next_tenth_ = tenth + 1;
  // Only for a run that lasts (or will last, at this pace) a few seconds.
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double expected_total = elapsed * static_cast<double>(total_) / static_cast<double>(steps_done);
  if (elapsed < kQuietStartS && expected_total < kQuietStartS) return;
  if (steps_done < total_) print(steps_done);
}

void Progress::finish(std::uint64_t steps_done) {
  if (!enabled_) return;
  if (tty_) {
    print(steps_done);
    out_ << "\n" << std::flush;
  } else if (shown_) {
    print(steps_done);
  }
}

}  // namespace tsswarm::app
