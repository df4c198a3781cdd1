#include "tsswarm/experiment/sequencing_experiment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tsswarm/experiment/task_draw.hpp"

namespace tsswarm::experiment {

SequencingExperiment::SequencingExperiment(TamPort& port, const SequencingParams& p, bool count_bytes)
    : port_(port), p_(p), count_bytes_(count_bytes) {
  if (!(p.task_duration_s >= 0) || !std::isfinite(p.task_duration_s))
    throw std::invalid_argument("task duration must be a finite number of seconds >= 0, got " +
                                std::to_string(p.task_duration_s));
  if (p.target_sequences < 1)
    throw std::invalid_argument("target sequences must be at least 1, got " + std::to_string(p.target_sequences));
}

void SequencingExperiment::init(std::uint64_t seed, int tam_count) {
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
    booths_.emplace_back(k, port_, judge, p_.task_duration_s, count_bytes_ ? tam_count : 0);
    port_.set_colour(k, draw.tam_colours[static_cast<std::size_t>(k)]);
    booths_.back().reset();
  }
}

TamBooth& SequencingExperiment::at(int tam) {
  if (tam < 0 || tam >= tasks())
    throw std::out_of_range("TAM " + std::to_string(tam) + " is not one of the experiment's " +
                            std::to_string(tasks()) + " TAMs");
  return booths_[static_cast<std::size_t>(tam)];
}

void SequencingExperiment::on_robot_entered(int tam, double t_s) {
  TamBooth& b = at(tam);
  // A booth that still holds a task in progress loses it (see TamBooth).
  if (b.state() == BoothState::working) ++record_.tasks_abandoned;
  b.robot_entered(t_s);
}

void SequencingExperiment::on_robot_left(int tam, double t_s) {
  if (at(tam).robot_left(t_s)) ++record_.tasks_abandoned;
}

void SequencingExperiment::on_byte(int tam, std::uint8_t b, double t_s) {
  TamBooth& booth = at(tam);
  const int bad_before = booth.bad_count_bytes();
  booth.byte_received(b, t_s);
  record_.bad_count_bytes += booth.bad_count_bytes() - bad_before;
}

void SequencingExperiment::step(double t_s) {
  for (TamBooth& b : booths_) b.step(t_s);
}

bool SequencingExperiment::finished() const { return record_.sequences() >= p_.target_sequences; }

}  // namespace tsswarm::experiment
