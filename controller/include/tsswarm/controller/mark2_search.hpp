#pragma once
// The Mark II distributed search of the permutation tree (thesis §4.1,
// Fig 4.2, 4.3, 4.5), as pure logic: no space, no robots, no messages. The
// controller feeds it what it hears (docs/controller-mark2.md, "Search").
//
// The guardians carry labels 0..m-1 (a, b, c, ... from the election); the
// candidates are the permutations of <0, 1, ..., m-1> in depth-first order of
// the permutation tree, which is lexicographic order: UPI 0 = abc, 1 = acb,
// 2 = bac, 3 = bca, 4 = cab, 5 = cba for m = 3, UPI 0..23 for m = 4. A guardian
// knows only its own label and how many switches it has made, hence its CND
// (its task's position in the current candidate) and M4PI.
//
// Switches are counted, not UPIs: M4PI = switches mod 4 and UPI = switches
// mod m!. Within the first m! candidates that is exactly the thesis's
// M4PI = UPI mod 4; it also keeps "the next candidate" one M4PI step ahead if
// a search ever wraps round past the last candidate (a wrong report for a
// right sequence, which a consistent run never produces).
//
// Why two bits are enough: a runner performs a task only at a guardian whose
// M4PI equals its own and reports to the last guardian with that M4PI, and a
// guardian acts on a report only for its current M4PI. So a report for
// candidate k means every guardian was at k when the runner passed, no
// guardian is ever more than one switch ahead of another, and M4PI tells
// "same", "one ahead" and "one behind" apart.
#include <array>
#include <cstdint>

namespace tsswarm::controller::mark2 {

inline constexpr int kMaxTasks = 7;

// m! for 1 <= m <= kMaxTasks; throws std::invalid_argument otherwise.
int factorial(int m);
// The candidate with unique permutation identifier `upi` (0 <= upi < m!):
// the labels in the order their tasks are to be done. Throws
// std::invalid_argument for m or upi out of range.
std::array<int, kMaxTasks> candidate(int m, int upi);
// Position (0..m-1) of `label`'s task in candidate `upi`: that guardian's CND.
int position(int m, int upi, int label);
// M4PI difference b - a in (-2, 2]: 0 same, 1 one ahead, -1 one behind,
// 2 undecidable (never happens under the invariant above).
int m4pi_delta(int a, int b);

// One guardian's part of the search.
class GuardianSearch {
 public:
  // Throws std::invalid_argument unless 3 <= m <= kMaxTasks and 0 <= label < m.
  GuardianSearch(int m, int label);

  int tasks() const { return m_; }
  int label() const { return label_; }
  long switches() const { return switches_; }
  int upi() const;
  int m4pi() const { return static_cast<int>(switches_ % 4); }
  int cnd() const { return position(m_, upi(), label_); }
  bool solved() const { return solved_; }

  // What the ring predecessor relays: its M4PI and its SOLVED flag. One step
  // ahead -> switch to the next candidate (and take SOLVED with it); same
  // M4PI with SOLVED -> solved. Anything else (behind, stale) is ignored.
  // Returns true if the guardian switched.
  bool on_ring(int m4pi, bool solved);

  enum class Outcome : std::uint8_t { ignored, switched, solved };
  // A runner reports the verdict on the candidate with `m4pi` that it has
  // just completed at this guardian's task. Acted on only for the current
  // candidate and while unsolved: wrong -> next candidate, right -> solved.
  Outcome on_report(int m4pi, bool right);

 private:
  int m_, label_;
  long switches_ = 0;
  bool solved_ = false;
};

// A runner's part: the candidate it is following (M4PI, -1 = none yet) and
// its CNT, the tasks of that candidate it has done.
struct RunnerSearch {
  int m4pi = -1;
  int cnt = 0;

  enum class Visit : std::uint8_t { perform, pass };
  // At a guardian of the search with `g_m4pi` and `g_cnd`: a guardian one
  // (or two) switches ahead means a switch the runner had not heard of
  // -> restart from CNT = 0 on that candidate; a guardian behind has not
  // heard of it yet -> pass. Perform iff the candidates agree and CND = CNT.
  Visit at_guardian(int g_m4pi, int g_cnd);
  // The TAM said DONE (not the last task): CNT + 1.
  void task_done() { ++cnt; }
  // The TAM gave the verdict (m-th task): a new attempt, same candidate
  // until a guardian tells of a switch.
  void verdict() { cnt = 0; }
};

}  // namespace tsswarm::controller::mark2
