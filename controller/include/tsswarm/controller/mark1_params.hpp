#pragma once
// Every value of the Mark I controller that the thesis leaves open, with its
// default. The reasons for each default are in docs/controller-mark1.md.
#include <cstdint>

namespace tsswarm::controller {

// Mark I (feedback after every task, §3.3) or Mark II (feedback only after a
// whole sequence, §4.1): variants of one controller sharing every mechanism
// they have in common (docs/controller-mark2.md).
enum class Variant : std::uint8_t { mark1, mark2 };

struct Mark1Params {
  Variant variant = Variant::mark1;
  int tasks = 3;  // m: number of tasks (TAMs) to sequence, 3..7 in Mark I, 3..4 in Mark II

  // Motion
  double speed_cm_s = 8.0;          // forward speed of runners (walk, follow)
  double turn_speed_cm_s = 4.0;     // wheel speed of an on-the-spot turn
  double walk_turn_probability = 0.05;  // random walk: chance per step of a turn
  int walk_max_turn_steps = 10;     // random walk: a turn lasts 1..max steps
  double avoid_threshold = 0.05;    // proximity vector length that triggers avoidance

  // Runner following the chain (Fig 3.13)
  double follow_distance_cm = 10.0;  // d-bar: target distance from the reference point
  double follow_gain = 0.08;         // rad of heading correction per cm of distance error

  // Link (Fig 3.7)
  double link_spacing_cm = 15.0;           // target spacing between chain members
  double link_spacing_tolerance_cm = 5.0;  // no distance correction within +-
  double link_spacing_stop_cm = 5.0;       // a link of a branch under construction with a neighbour nearer than the tolerance corrects until within +- this (<= the tolerance)
  double link_alignment_tolerance_deg = 10.0;  // no alignment correction within +-
  double link_alignment_stop_deg = 10.0;  // once correcting, a link aligns until within +- this (<= the tolerance)
  double link_speed_cm_s = 3.0;            // speed of link corrections
  bool link_close_gaps_when_established = true;  // thesis: false (links freeze)
  bool link_gaps_own_neighbours_only = false;    // an established link closes gaps only towards its identified neighbours
  double link_reach_unseen_s = 0.0;  // an established link moves towards its own neighbour heard but not seen for this long (0 = off)
  double link_keep_predecessor_s = 0.0;  // a link or tail of a branch under construction goes back to its own predecessor heard but out of the camera's sight for this long (0 = off)
  double chain_tam_clearance_cm = 22.0;    // links and tails keep this far from a TAM's LED

  // Tail (Fig 3.9, 3.10)
  double tail_spacing_tolerance_cm = 5.0;  // the tail corrects its spacing beyond +-
  double tail_join_timeout_s = 15.0;   // no join for this long -> sweep
  double tail_sweep_speed_cm_s = 3.0;  // sweep motion speed
  double tail_sweep_move_s = 2.0;      // sweep: move for ...
  double tail_sweep_pause_s = 2.0;     // ... then pause for ...
  double tail_probe_cm = 0.0;          // after the timeout, drive this far out along the branch; sweep only if blocked (0 = always sweep, the thesis)
  double tail_probe_every_s = 20.0;    // a sweeping tail probes again after this long
  bool tail_probe_unless_guardian = true;  // a tail that hears a guardian it may close on sweeps without probing
  int max_branch_links = 0;            // a branch stops recruiting at this many links (0 = no limit)
  bool tail_sweep_reverse = false;     // a sweep that makes no headway reverses (thesis §3.5, fix 3)
  double t_res_timeout_s = 2.0;        // a runner's T_REQ without T_RES expires
  double guardian_detect_cm = 30.0;    // a tail that sees a guardian this close closes the branch

  // Guardian
  double guardian_exit_cm = 25.0;      // drive straight out of the TAM this far
  double task_entry_cm = 30.0;         // a runner enters a TAM seen this close (camera)

  // Runner around a guardian (it revolves at follow_distance_cm)
  double g_ntf_s = 3.0;                // send G_NTF for this long while revolving

  // Inhibition
  double inhibition_leave_probability = 0.3;  // inhibited runner leaves instead of waiting
  double inhibition_timeout_s = 5.0;          // resume after this long without INH
  double inhibition_range_cm = 30.0;          // INH heard closer than this inhibits

  // Mark II
  double branch_contact_cm = 20.0;  // a tail this close to another branch's member reports a contact (merging)
};

}  // namespace tsswarm::controller
