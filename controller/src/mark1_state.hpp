#pragma once
// The Mark I state machine's data and its per-role step functions. Internal
// to the controller library: mark1_controller.cpp (dispatch, messages, motion
// primitives), mark1_runner.cpp, mark1_guardian.cpp, mark1_chain.cpp.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "mark1_perception.hpp"
#include "tsswarm/controller/mark1_controller.hpp"
#include "tsswarm/controller/mark2_search.hpp"

namespace tsswarm::controller {

// The controller's sources (mark1_*.cpp, mark2_guardian.cpp) name these
// without the prefix.
using mark1::Heard;
using mark1::Message;
using mark1::Sender;
using mark1::V2;

struct Mark1Controller::State {
  State(const hal::RobotDevices& d, const Mark1Params& p);

  hal::RobotDevices dev;
  Mark1Params p;
  mark1::Perception per;
  std::array<hal::ProximityReading, hal::kProximityCount> prox{};
  double now = 0;  // s, from the step clock
  double odo_heading = 0;  // rad, integrated from the wheel commands

  Role role = Role::runner;
  RunnerMode mode = RunnerMode::explore;
  double mode_since = 0;

  // ---- outputs of this step
  double wl = 0, wr = 0;  // wheel speeds, cm/s
  std::optional<mark1::Message> out_all;  // sent on every emitter (none = silent)
  std::optional<mark1::Message> out_dir;  // T_DIR variant, on one emitter
  int dir_emitter = -1;

  // ---- runner
  int cnt = 0;
  int walk_turn_steps = 0, walk_turn_sign = 1;
  // Guardian last dealt with: its G_ADVs are ignored until we are away.
  int ignore_guardian = -1;
  double ignore_until = 0;
  // G_NTF to send while revolving (after a performed task).
  bool ntf_pending = false;
  bool ntf_feed = false;
  int ntf_cnt = 0;
  std::uint8_t ntf_colour = 0;
  double ntf_until = 0;
  // Task being approached.
  bool approach_unattended = false;  // no guardian: become its guardian
  int approach_guardian = -1;        // guardian's ID (-1 = none)
  std::uint8_t approach_colour = 0;  // task colour code
  int approach_tries = 0;
  double tam_seen_t = 0;             // last time the camera saw the TAM
  // Unattended TAM: find its opening by circling the LED both ways until
  // blocked (phase 0 go near, 1 circle CCW, 2 circle CW, 3 back to the middle,
  // 4 straight in). Angles are directions LED -> robot in the odometry frame.
  int scan_phase = 0;
  double scan_a = 0, scan_b = 0, scan_mid = 0, scan_since = 0;
  // Guided entry: the booth's axis (direction LED -> guardian, odometry frame).
  bool axis_known = false;
  double axis_odo = 0;
  mark1::V2 guardian_pos;
  double guardian_seen_t = -1e9;
  double backoff_until = 0;          // reversing out of a failed entry
  double backoff_turn = 0;
  // In the TAM.
  std::optional<bool> feedback;      // right / wrong from the TAM
  double exit_driven_cm = 0;
  bool exit_aligned = false;
  double entry_heading = 0;  // odometry heading when the TAM said HELLO
  // T protocol (runner side).
  int tail_id = -1;                  // tail we asked
  std::uint8_t tail_brn = 0, tail_link_no = 0;  // its BRN and LNK_NO
  std::uint8_t join_brn = 0, join_link_no = 0;
  double ignore_tdir_until = 0;
  // Inhibition.
  double inhibit_heard_t = -1e9;
  std::array<double, 8> busy_until{};  // per colour code: do not try to enter before
  std::array<double, 8> guarded_t{-1e9, -1e9, -1e9, -1e9, -1e9, -1e9, -1e9, -1e9};  // last G_ADV per colour code
  double leave_until = 0;
  double blocked_since = -1;  // following, but blocked by others since

  // ---- guardian
  int cnd = 0;
  bool conf = false;
  std::uint8_t colour = 0;
  bool in_chain = false;
  bool g_est = false;
  bool g_tail = false;   // acting as tail of a branch
  bool complete = false;
  std::vector<std::pair<int, double>> ntf_done;  // runner ID -> time applied
  int echo_id = -1;      // runner whose inhibition is echoed
  double echo_until = 0;

  // ---- chain (link / tail / guardian as tail)
  std::uint8_t brn = 0;
  std::uint8_t link_no = 0;
  bool est = false;       // link frozen
  bool aligning = false;  // link: correcting its alignment (p.link_alignment_stop_deg)
  bool spacing = false;   // link: correcting its spacing (p.link_spacing_stop_cm)
  double pred_unseen_since = -1, succ_unseen_since = -1;  // established link: own neighbour out of sight since (s)
  double pred_lost_since = -1;  // link / tail of a branch under construction: own predecessor out of sight since (s)
  double last_join_t = 0; // tail: last time a runner joined (or tail since)
  int tres_id = -1;       // tail: runner (or guardian) the T_RES is for
  double tres_until = 0;
  bool closing = false;   // tail: handing over to a guardian
  int closing_guardian = -1;
  double sweep_phase_t = 0;
  double sweep_sign = 1.0;       // tail: +1 anticlockwise round the predecessor, -1 clockwise
  bool sweep_tracking = false;   // tail: inside a move phase of the sweep
  double sweep_start_around = 0; // tail: direction predecessor -> tail at its start, rad (odometry)
  int sweep_stalls = 0;          // tail: move phases in a row without headway
  bool probing = false;          // tail: driving out to feel for a wall (p.tail_probe_cm)
  double probe_until = 0;        // tail: end of the outward drive, s
  bool sweeping = false;         // tail: a probe met an obstacle; sweep ...
  double sweeping_since = 0;     // ... since then, s
  double last_dir = mark1::kPi;  // tail: bearing of the T_DIR sector

  // ---- Mark II (docs/controller-mark2.md)
  bool mk2 = false;  // p.variant == mark2
  mark1::Layout layout = mark1::Layout::mark1;
  // Links and tails: the ring state last heard from the ring predecessor,
  // re-sent every step until it changes (a relay never depends on one packet).
  struct Relay {
    bool valid = false;
    bool elect = true;
    std::uint8_t m4pi = 0;
    bool solved = false;
    std::uint8_t source_id = 0;
  };
  Relay relay;
  // Guardian.
  Mark2Phase phase = Mark2Phase::election;
  std::uint8_t elect_max = 0;  // largest ID heard in the election (own ID at first)
  bool leader = false;
  int label = -1;
  std::optional<mark2::GuardianSearch> search;
  int in_tag = -1;             // the branch that closed on this guardian ...
  std::uint8_t in_link_no = 0; // ... and its last member: the ring predecessor
  int ack_id = -1;             // the tail accepted: acknowledged (T_RES to it) until ack_until
  double ack_until = 0;
  // Link (the former tail): the guardian its branch closed on.
  int closed_on = -1;
  // Tail: contacts with members of another branch.
  int contacts = 0;
  bool in_contact = false;
  // Runner.
  mark2::RunnerSearch rs;
  int ntf_m4pi = 0;
  bool heard_working = false;
  std::optional<std::uint8_t> tam_verdict;  // DONE / RIGHT / WRONG byte

  // ---- steps
  void step();
  void sense();
  void act();

  void runner_step();
  void guardian_step();
  void guardian_step_mark2();
  void update_relay();
  void check_contacts();
  mark1::Message guardian_ring_message() const;
  void link_step();
  void tail_step();

  // runner helpers
  void explore();
  bool consider_guardians();
  bool consider_unattended_task();
  bool consider_tail_join();
  bool consider_inhibition();
  void approach_step();
  bool unattended_entry(const mark1::Seen& tam);
  void guided_entry(const mark1::Seen& tam);
  void in_tam_step();
  void exit_step();
  void request_step();
  void acknowledge_step();
  void become_guardian(bool positive);
  void start_exit();
  void start_approach(std::uint8_t code, int guardian);
  void set_mode(RunnerMode m);
  mark1::Message runner_message() const;

  // guardian helpers (Mark I and Mark II, mark1_chain.cpp)
  bool first_report(std::uint8_t runner_id);  // a runner's report not yet applied this visit
  void prune_reports();
  void hear_inhibition_requests();           // INH from runners at our task: echo them
  bool guardian_tail_step(mark1::Message& m);  // our own branch's T protocol; true = m addressed
  void echo_inhibition(mark1::Message& m);   // the INH echo, on m and on the T_DIR

  // chain helpers
  const mark1::Heard* find_member(std::uint8_t brn, std::uint8_t link_no) const;
  V2 toward_unseen(const mark1::Heard* h, double& unseen_since, double after_s) const;
  const mark1::Seen* seen_of(const mark1::Heard* h) const;  // the camera robot matched with h, if any
  bool in_sight(const mark1::Heard* h) const;
  bool unreached_guardian(const mark1::Heard& h) const;
  bool tail_motion(const mark1::Seen* pred, bool in_place, V2& v);
  void tail_probe_blocked();
  double tail_sweep_speed() const;
  const mark1::Heard* predecessor() const;
  const mark1::Heard* successor() const;
  bool tail_protocol(mark1::Message& m, double dir_bearing, bool offer);
  mark1::Message chain_message() const;
  mark1::V2 tam_clearance() const;

  // motion
  void drive_heading(double heading_rad, double speed_cm_s);
  void move_vector(mark1::V2 v, double speed_cm_s);  // forward or backward
  void spin(double sign, double speed_cm_s);
  void stop() { wl = wr = 0; }
  bool obstacle_ahead(double threshold) const;
  mark1::V2 proximity_vector() const;
  void random_walk();
  bool follow_chain(int ignore_id);
};

}  // namespace tsswarm::controller
