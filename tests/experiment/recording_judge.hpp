#pragma once
// A TaskJudge that records every call and answers a fixed byte, for the
// booth tests.
#include <cstdint>
#include <vector>

#include "tsswarm/experiment/task_judge.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::experiment::testing {

struct RecordingJudge final : TaskJudge {
  struct Call {
    int tam;
    std::uint8_t robot;
    int count;
    double t;
  };
  std::uint8_t task_completed(int tam, std::uint8_t robot_id, int count, double t_s) override {
    calls.push_back({tam, robot_id, count, t_s});
    return answer;
  }
  std::vector<Call> calls;
  std::uint8_t answer = TAM_ROBOT_RIGHT;
};

}  // namespace tsswarm::experiment::testing
