#include "tsswarm/experiment/tam_booth.hpp"

#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {

TamBooth::TamBooth(int tam, TamPort& port, TaskJudge& judge, double task_duration_s)
    : tam_(tam), port_(&port), judge_(&judge), duration_s_(task_duration_s) {}

void TamBooth::send(std::optional<std::uint8_t> b) {
  byte_ = b;
  port_->set_robot_byte(tam_, b);
}

void TamBooth::reset() {
  state_ = BoothState::empty;
  robot_id_.reset();
  completed_ = abandoned_ = 0;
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
  send(std::nullopt);
  return abandoned;
}

void TamBooth::byte_received(std::uint8_t b, double t_s) {
  if (state_ != BoothState::greeting) return;
  robot_id_ = b;
  id_time_s_ = t_s;
  state_ = BoothState::working;
  send(TAM_ROBOT_WORKING);
}

void TamBooth::step(double t_s) {
  if (state_ != BoothState::working || t_s - id_time_s_ < duration_s_ - kTimeSlackS) return;
  ++completed_;
  state_ = BoothState::verdict;
  send(judge_->task_completed(tam_, *robot_id_, t_s));
}

}  // namespace tsswarm::experiment
