#pragma once
// The fixture of the sequencing-experiment tests (Mark I and Mark II): an
// experiment of type E on a FakeTamPort, a clock t_, and a robot's visit to a
// TAM as the TAM layer sees it.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <optional>

#include "fake_tam_port.hpp"
#include "tsswarm/experiment/sequencing_experiment.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment::testing {

template <class E>
class ExperimentFixture : public ::testing::Test {
 protected:
  void start(int m, std::uint64_t seed = 1, SequencingParams p = {}) {
    exp_ = std::make_unique<E>(port, p);
    exp_->init(seed, m);
  }
  E& exp() { return *exp_; }
  int hidden(int i) const { return exp_->record().hidden_tams[static_cast<std::size_t>(i)]; }

  // Robot `id` drives into TAM k at time t_ and answers HELLO with its ID.
  // With `count` (Mark II) it repeats its ID once more before it hears
  // WORKING and then sends its count byte for `count` tasks done. It stays
  // for the task duration and leaves; returns the verdict it heard.
  std::optional<std::uint8_t> visit(int k, std::uint8_t id, std::optional<int> count) {
    exp().on_robot_entered(k, t_);
    exp().step(t_);
    EXPECT_EQ(port.now(k), TAM_ROBOT_HELLO);
    t_ += 0.2;
    exp().on_byte(k, id, t_);
    exp().step(t_);
    EXPECT_EQ(port.now(k), TAM_ROBOT_WORKING);
    if (count) {
      t_ += 0.1;
      exp().on_byte(k, id, t_);
      exp().step(t_);
      t_ += 0.1;
      exp().on_byte(k, tam_robot_count_byte(id, static_cast<std::uint8_t>(*count)), t_);
      exp().step(t_);
      EXPECT_EQ(port.now(k), TAM_ROBOT_WORKING);
    }
    t_ += exp().params().task_duration_s;
    exp().step(t_);
    const auto verdict = port.now(k);
    t_ += 0.5;
    exp().on_robot_left(k, t_);
    exp().step(t_);
    EXPECT_EQ(port.now(k), std::nullopt);
    t_ += 1.0;
    return verdict;
  }

  FakeTamPort port;
  std::unique_ptr<E> exp_;
  double t_ = 1.0;
};

}  // namespace tsswarm::experiment::testing
