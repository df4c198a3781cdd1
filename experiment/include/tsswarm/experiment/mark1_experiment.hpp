#pragma once
// The Mark I task-sequencing experiment (thesis §3.3, §3.4): each run draws a
// hidden order of the m TAMs and a colour per TAM; a robot learns right or
// wrong immediately after each task.
//
// A robot's progress (keyed by its ID) is the number of tasks of the hidden
// sequence it has done in order. A task at TAM k is RIGHT iff k is the
// (progress + 1)-th TAM of the sequence; RIGHT advances the progress, WRONG
// leaves it unchanged. When the progress reaches m the robot has completed
// one correct sequence (counted with its time) and starts again from 0.
// The run is finished at the target number of sequences.
#include <cstdint>
#include <vector>

#include "tsswarm/experiment/experiment.hpp"
#include "tsswarm/experiment/robot_ledger.hpp"
#include "tsswarm/experiment/sequencing_params.hpp"
#include "tsswarm/experiment/sequencing_record.hpp"
#include "tsswarm/experiment/tam_booth.hpp"
#include "tsswarm/experiment/tam_port.hpp"
#include "tsswarm/experiment/task_judge.hpp"

namespace tsswarm::experiment {

class Mark1Experiment final : public Experiment, private TaskJudge {
 public:
  // Throws std::invalid_argument for a target below 1 or a negative or
  // non-finite task duration.
  explicit Mark1Experiment(TamPort& port, const SequencingParams& p = {});

  // m = tam_count, 1..kMaxTasks (the app requires 3 or more, as the thesis).
  void init(std::uint64_t seed, int tam_count) override;
  void on_robot_entered(int tam, double t_s) override;
  void on_robot_left(int tam, double t_s) override;
  void on_byte(int tam, std::uint8_t b, double t_s) override;
  void step(double t_s) override;
  bool finished() const override;

  const SequencingParams& params() const { return p_; }
  int tasks() const { return static_cast<int>(booths_.size()); }
  const SequencingRecord& record() const { return record_; }
  const RobotLedger& ledger() const { return ledger_; }
  const TamBooth& booth(int tam) const { return booths_.at(static_cast<std::size_t>(tam)); }

 private:
  std::uint8_t task_completed(int tam, std::uint8_t robot_id, double t_s) override;
  TamBooth& at(int tam);

  TamPort& port_;
  SequencingParams p_;
  std::vector<TamBooth> booths_;
  RobotLedger ledger_;
  SequencingRecord record_;
};

}  // namespace tsswarm::experiment
