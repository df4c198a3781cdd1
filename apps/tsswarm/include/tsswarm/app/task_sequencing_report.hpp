#pragma once
// The task-sequencing outcome of a run (thesis §3.4), as the results JSON's
// "task_sequencing" block reports it. The runner fills it from the TAM
// experiment; the chain fields come from a RunMonitor (run_monitor.hpp) and
// stay null until the chain monitor exists.
#include <optional>
#include <string>
#include <vector>

#include "tsswarm/hal/colour.hpp"

namespace tsswarm::app {

// The chain invariants of thesis §3.3, checked by the chain monitor at every
// step (chain_monitor.hpp).
struct ChainInvariants {
  long long steps_checked = 0;
  long long two_tails_steps = 0;          // steps with > 1 tail in some branch
  long long two_guardians_steps = 0;      // steps with > 1 guardian of some task
  long long contradicting_steps = 0;      // steps with a confident guardian whose CND is wrong
  // Mark II (thesis §4.1): the election and the search.
  long long two_leaders_steps = 0;        // steps with more than one guardian elected
  long long duplicate_label_steps = 0;    // steps with two guardians of the same label
  long long candidate_split_steps = 0;    // steps with guardians more than one switch apart
  long long slow_agreement_steps = 0;     // steps in a disagreement on the candidate older than the bound
  std::string first_violation;            // "t = ... s: ..." of the first one, empty if none
  bool ok() const {
    return two_tails_steps == 0 && two_guardians_steps == 0 && contradicting_steps == 0 && two_leaders_steps == 0 &&
           duplicate_label_steps == 0 && candidate_split_steps == 0 && slow_agreement_steps == 0;
  }
};

// What the chain monitor saw of a Mark II run's loop, election and search.
struct Mark2Report {
  std::optional<double> loop_closed_s;   // the leader's ID came back round: the loop is closed
  std::optional<double> labelled_s;      // every guardian has its label and searches
  std::optional<double> solved_s;        // a guardian heard RIGHT: the search is over
  int candidates_tested = 0;             // candidates visited (1 + the most switches of any guardian)
  int final_upi = -1;                    // the candidate of the leader at the end (-1: no search)
  int hidden_upi = -1;                   // the hidden sequence as a candidate of the labels (-1: no labels)
  std::vector<int> branch_sizes;         // links of each branch when the loop closed (or at the end)
  int branch_contacts = 0;               // tails that touched another branch (merging)
  double agreement_bound_s = 0;          // the bound of slow_agreement_steps
  double longest_disagreement_s = 0;     // the longest time guardians disagreed on the candidate
};

struct TaskSequencingReport {
  std::string variant;  // experiment.variant ("mark1")
  int m = 0;            // tasks = TAMs
  std::vector<hal::Colour> hidden_sequence;  // the correct order, as the TAMs' colours
  std::vector<double> sequence_times_s;      // completion time of each correct sequence
  int target_sequences = 0;
  double task_duration_s = 0;
  int tasks_right = 0, tasks_wrong = 0, tasks_abandoned = 0;
  bool success = false;  // target reached before the time cap

  // Filled by the chain monitor (RunMonitor::fill), null until then.
  std::optional<double> chain_complete_s;  // the chain linked every guardian
  std::optional<int> chain_members;        // guardians, links and tail at the end
  std::optional<std::string> failure_cause;  // why an unsuccessful run failed
  std::optional<ChainInvariants> invariants;
  std::optional<Mark2Report> mark2;  // Mark II runs only

  int sequences() const { return static_cast<int>(sequence_times_s.size()); }
  // Time of the n-th correct sequence (1-based), if reached.
  std::optional<double> time_to(int n) const {
    if (n < 1 || n > sequences()) return std::nullopt;
    return sequence_times_s[static_cast<std::size_t>(n - 1)];
  }
};

}  // namespace tsswarm::app
