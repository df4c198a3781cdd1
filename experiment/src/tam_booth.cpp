#include "tsswarm/experiment/tam_booth.hpp"

#include <stdexcept>
#include <string>

#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {

TamBooth::TamBooth(int tam, TamPort& port, TaskJudge& judge, double task_duration_s, int count_limit)
    : tam_(tam), port_(&port), judge_(&judge), duration_s_(task_duration_s), count_limit_(count_limit) {
  if (count_limit < 0)
    throw std::invalid_argument("a booth's count limit is 0 (no count bytes) or the number of tasks, got " +
                                std::to_string(count_limit));
}

void TamBooth::send(std::optional<std::uint8_t> b) {
  byte_ = b;
  port_->set_robot_byte(tam_, b);
}

void TamBooth::reset() {
  state_ = BoothState::empty;
  robot_id_.reset();
  count_.reset();
  completed_ = abandoned_ = bad_counts_ = 0;
  send(std::nullopt);
}

void TamBooth::robot_entered(double t_s) {
  if (state_ != BoothState::empty) robot_left(t_s);
  state_ = BoothState::greeting;
  send(TAM_ROBOT_HELLO);
}

bool TamBooth::robot_left(double) {
  const bool abandoned = state_ == BoothState::working;
  if (abandoned) ++abandoned_;
  state_ = BoothState::empty;
  robot_id_.reset();
  count_.reset();
  send(std::nullopt);
  return abandoned;
}

void TamBooth::byte_received(std::uint8_t b, double t_s) {
  if (state_ == BoothState::working && uses_count_byte()) {
    count_byte_received(b);
    return;
  }
  if (state_ != BoothState::greeting) return;
  robot_id_ = b;
  id_time_s_ = t_s;
  state_ = BoothState::working;
  send(TAM_ROBOT_WORKING);
}

void TamBooth::count_byte_received(std::uint8_t b) {
  if (count_) return;  // the count came already
  const int c = tam_robot_count_from_byte(*robot_id_, b);
  if (c < 0) return;  // the ID repeated
  if (c >= count_limit_) {
    ++bad_counts_;
    return;
  }
  count_ = c;
}

void TamBooth::step(double t_s) {
  if (state_ != BoothState::working || t_s - id_time_s_ < duration_s_ - kTimeSlackS) return;
  if (uses_count_byte() && !count_) return;
  ++completed_;
  state_ = BoothState::verdict;
  send(judge_->task_completed(tam_, *robot_id_, count_.value_or(-1), t_s));
}

}  // namespace tsswarm::experiment
