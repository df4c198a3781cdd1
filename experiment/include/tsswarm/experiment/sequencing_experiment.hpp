#pragma once
// What the task-sequencing experiments (Mark I, Mark II) share: one TamBooth
// per TAM, the run's secrets drawn from the seed (the hidden order of the m
// TAMs and a colour per TAM, draw_tasks), the per-robot ledger, the record,
// and the routing of TAM events to the booths (with abandoned tasks
// counted). A derived experiment only judges completed tasks (TaskJudge).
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

class SequencingExperiment : public Experiment, protected TaskJudge {
 public:
  // m = tam_count, 1..kMaxTasks (the app requires 3 or more, as the thesis).
  void init(std::uint64_t seed, int tam_count) override;
  void on_robot_entered(int tam, double t_s) override;
  void on_robot_left(int tam, double t_s) override;
  void on_byte(int tam, std::uint8_t b, double t_s) override;
  void step(double t_s) override;
  // At the target number of correct sequences.
  bool finished() const override;

  const SequencingParams& params() const { return p_; }
  int tasks() const { return static_cast<int>(booths_.size()); }
  const SequencingRecord& record() const { return record_; }
  const RobotLedger& ledger() const { return ledger_; }
  const TamBooth& booth(int tam) const { return booths_.at(static_cast<std::size_t>(tam)); }

 protected:
  // `count_bytes`: the booths wait for the robots' count bytes (Mark II).
  // Throws std::invalid_argument for a target below 1 or a negative or
  // non-finite task duration.
  SequencingExperiment(TamPort& port, const SequencingParams& p, bool count_bytes);

  RobotLedger& ledger_mut() { return ledger_; }
  SequencingRecord& record_mut() { return record_; }

 private:
  TamBooth& at(int tam);

  TamPort& port_;
  SequencingParams p_;
  bool count_bytes_;
  std::vector<TamBooth> booths_;
  RobotLedger ledger_;
  SequencingRecord record_;
};

}  // namespace tsswarm::experiment
