#pragma once
// The controller of one TAM: the byte dialogue with the robot inside
// (protocol/tam_robot.h, docs/protocols/tam-robot.md).
//
//   empty     --robot enters-->          greeting  (sends TAM_ROBOT_HELLO)
//   greeting  --first byte = robot ID--> working   (sends TAM_ROBOT_WORKING)
//   working   --task duration elapsed--> verdict   (sends the judge's byte)
//   any       --robot leaves-->          empty     (silent)
//
// Bytes in any other state (empty, working, verdict) are ignored: the robot
// repeats its ID every step, and only the first one after HELLO counts. A
// robot that leaves while working has not performed the task (abandoned).
//
// With count bytes (Mark II booths), the robot also tells its count while
// working: the booth ignores bytes equal to the ID (repetitions still in
// flight), takes the first other byte whose count (tam_robot_count_from_byte)
// is below the limit m and ignores the rest; out-of-range counts are ignored
// and counted (bad_count_bytes). The verdict then waits for both the task
// duration and a valid count; a robot leaving before is abandoned as above.
#include <cstdint>
#include <optional>

#include "tsswarm/experiment/tam_port.hpp"
#include "tsswarm/experiment/task_judge.hpp"

namespace tsswarm::experiment {

enum class BoothState : std::uint8_t { empty, greeting, working, verdict };

class TamBooth {
 public:
  // `task_duration_s` (> 0 is sensible; 0 completes at the next step) is how
  // long a robot must stay after its ID was received. `count_limit` = 0: no
  // count bytes (Mark I, the judge gets count -1); m >= 1: the booth waits
  // for a count byte carrying a count 0..m-1 (Mark II). Throws
  // std::invalid_argument for a negative `count_limit`.
  TamBooth(int tam, TamPort& port, TaskJudge& judge, double task_duration_s, int count_limit = 0);

  // Back to empty and silent (start of a run).
  void reset();
  // A robot entered. If the booth was not empty (a lost "left" report), the
  // dialogue in progress is dropped first, as if that robot had left.
  void robot_entered(double t_s);
  // The robot left. Returns true if it abandoned a task in progress.
  bool robot_left(double t_s);
  void byte_received(std::uint8_t b, double t_s);
  // Completes the task once the duration has elapsed since the ID came in
  // (and, with count bytes, a valid count has come in).
  void step(double t_s);

  int tam() const { return tam_; }
  BoothState state() const { return state_; }
  // Whether this booth waits for count bytes, and the counts it accepts (0..limit-1).
  bool uses_count_byte() const { return count_limit_ > 0; }
  int count_limit() const { return count_limit_; }
  // The ID of the robot inside, once received (working, verdict).
  std::optional<std::uint8_t> robot_id() const { return robot_id_; }
  // The count the robot inside gave, once received (count bytes only).
  std::optional<int> robot_count() const { return count_; }
  // The byte the booth repeats now (nullopt = silent).
  std::optional<std::uint8_t> byte_to_robot() const { return byte_; }
  // Tasks completed and abandoned at this booth since reset().
  int tasks_completed() const { return completed_; }
  int tasks_abandoned() const { return abandoned_; }
  // Count bytes ignored because their count was not below the limit, since reset().
  int bad_count_bytes() const { return bad_counts_; }

  // Floating-point slack on the task duration, s: times are sums of 100 ms
  // steps, so 2 s may come out as 1.9999999999999998.
  static constexpr double kTimeSlackS = 1e-9;

 private:
  void send(std::optional<std::uint8_t> b);
  void count_byte_received(std::uint8_t b);

  int tam_;
  TamPort* port_;
  TaskJudge* judge_;
  double duration_s_;
  int count_limit_;
  BoothState state_ = BoothState::empty;
  std::optional<std::uint8_t> robot_id_;
  std::optional<int> count_;
  std::optional<std::uint8_t> byte_;
  double id_time_s_ = 0;
  int completed_ = 0, abandoned_ = 0, bad_counts_ = 0;
};

}  // namespace tsswarm::experiment
