#pragma once
// What a task-sequencing experiment knows of each robot, keyed by the
// one-byte ID the robot gives the TAMs: the TAMs of its current attempt at
// the sequence, in order, and its completed sequences.
//
// Mark I appends a task only when it was right (so the attempt is the
// correct prefix done so far, and its length the robot's progress); Mark II
// appends every task and judges the attempt once it holds m tasks. Both
// restart the attempt after a whole sequence.
#include <array>
#include <cstdint>
#include <vector>

namespace tsswarm::experiment {

class RobotLedger {
 public:
  // A task the ledger did not see: matches no TAM of any sequence.
  static constexpr int kUnknownTam = -1;

  // The robot's current attempt (empty for a robot never seen).
  const std::vector<int>& attempt(std::uint8_t robot_id) const { return robots_[robot_id].attempt; }
  // Length of the current attempt.
  int progress(std::uint8_t robot_id) const { return static_cast<int>(robots_[robot_id].attempt.size()); }
  void append(std::uint8_t robot_id, int tam) { robots_[robot_id].attempt.push_back(tam); }
  // Makes the attempt `length` tasks long: keeps its first `length` TAMs, or
  // pads it with kUnknownTam (Mark II, when the robot's count and the ledger
  // disagree). Throws std::invalid_argument for a negative length.
  void resize(std::uint8_t robot_id, int length);
  // Ends the attempt; `completed` counts it as a whole correct sequence.
  void restart(std::uint8_t robot_id, bool completed);
  int sequences(std::uint8_t robot_id) const { return robots_[robot_id].sequences; }
  // Forgets everything (start of a run).
  void clear();

 private:
  struct Robot {
    std::vector<int> attempt;
    int sequences = 0;
  };
  std::array<Robot, 256> robots_{};
};

}  // namespace tsswarm::experiment
