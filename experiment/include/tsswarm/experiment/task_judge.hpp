#pragma once
// The experiment's side of a booth's dialogue: a TamBooth asks its judge what
// to tell a robot that has just completed the task (RIGHT / WRONG in Mark I,
// DONE or the verdict on the whole sequence in Mark II).
#include <cstdint>

namespace tsswarm::experiment {

class TaskJudge {
 public:
  virtual ~TaskJudge() = default;
  // Robot `robot_id` has stayed in TAM `tam` for the whole task duration and
  // so performed the task at time `t_s`. `count` is the number of tasks the
  // robot said it had already done in its current attempt (its Mark II count
  // byte, 0..m-1), or -1 from a booth without count bytes (Mark I). Returns
  // the byte the booth repeats to it until it leaves (a TAM_ROBOT_* value of
  // protocol/tam_robot.h).
  virtual std::uint8_t task_completed(int tam, std::uint8_t robot_id, int count, double t_s) = 0;
};

}  // namespace tsswarm::experiment
