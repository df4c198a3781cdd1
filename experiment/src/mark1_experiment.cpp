#include "tsswarm/experiment/mark1_experiment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tsswarm/experiment/task_draw.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment {

Mark1Experiment::Mark1Experiment(TamPort& port, const SequencingParams& p) : port_(port), p_(p) {
  if (!(p.task_duration_s >= 0) || !std::isfinite(p.task_duration_s))
    throw std::invalid_argument("task duration must be a finite number of seconds >= 0, got " +
                                std::to_string(p.task_duration_s));
  if (p.target_sequences < 1)
    throw std::invalid_argument("target sequences must be at least 1, got " + std::to_string(p.target_sequences));
}

void Mark1Experiment::init(std::uint64_t seed, int tam_count) {
  const TaskDraw draw = draw_tasks(seed, tam_count);
  record_ = SequencingRecord{};
  record_.hidden_tams = draw.sequence;
  record_.tam_colours = draw.tam_colours;
  for (const int k : draw.sequence) record_.hidden_colours.push_back(draw.tam_colours[static_cast<std::size_t>(k)]);
  ledger_.clear();
  booths_.clear();
  booths_.reserve(static_cast<std::size_t>(tam_count));
  TaskJudge& judge = *this;
  for (int k = 0; k < tam_count; ++k) {
    booths_.emplace_back(k, port_, judge, p_.task_duration_s);
    port_.set_colour(k, draw.tam_colours[static_cast<std::size_t>(k)]);
    booths_.back().reset();
  }
}

TamBooth& Mark1Experiment::at(int tam) {
  if (tam < 0 || tam >= tasks())
    throw std::out_of_range("TAM " + std::to_string(tam) + " is not one of the experiment's " +
                            std::to_string(tasks()) + " TAMs");
  return booths_[static_cast<std::size_t>(tam)];
}

void Mark1Experiment::on_robot_entered(int tam, double t_s) {
  TamBooth& b = at(tam);
  // A booth that still holds a task in progress loses it (see TamBooth).
  if (b.state() == BoothState::working) ++record_.tasks_abandoned;
  b.robot_entered(t_s);
}

void Mark1Experiment::on_robot_left(int tam, double t_s) {
  if (at(tam).robot_left(t_s)) ++record_.tasks_abandoned;
}

void Mark1Experiment::on_byte(int tam, std::uint8_t b, double t_s) { at(tam).byte_received(b, t_s); }

void Mark1Experiment::step(double t_s) {
  for (TamBooth& b : booths_) b.step(t_s);
}

bool Mark1Experiment::finished() const { return record_.sequences() >= p_.target_sequences; }

std::uint8_t Mark1Experiment::task_completed(int tam, std::uint8_t robot_id, double t_s) {
  const int m = tasks();
  const int progress = ledger_.progress(robot_id);
  if (record_.hidden_tams[static_cast<std::size_t>(progress)] != tam) {
    ++record_.tasks_wrong;
    return TAM_ROBOT_WRONG;
  }
  ++record_.tasks_right;
  ledger_.append(robot_id, tam);
  if (progress + 1 == m) {
    ledger_.restart(robot_id, true);
    record_.sequence_times_s.push_back(t_s);
  }
  return TAM_ROBOT_RIGHT;
}

}  // namespace tsswarm::experiment
