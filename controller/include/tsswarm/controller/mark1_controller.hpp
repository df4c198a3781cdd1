#pragma once
// TS-Swarm Mark I_m (thesis §3.3): the probabilistic finite state machine with
// the roles runner, guardian, link and tail. Written only against hal/; the
// same code runs in the simulator and on the robot. One instance per robot,
// no global state. The behaviour and every choice the thesis leaves open are
// described in docs/controller-mark1.md.
#include <cstdint>
#include <memory>

#include "tsswarm/controller/mark1_params.hpp"
#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/robot_devices.hpp"

namespace tsswarm::controller {

enum class Role : std::uint8_t { runner, guardian, link, tail };
const char* role_name(Role r);

// What a runner is doing (docs/controller-mark1.md, "Runner").
enum class RunnerMode : std::uint8_t {
  explore,     // random walk, or following the chain when one is seen
  request,     // stopped, T_REQ sent, waiting for the tail's T_RES
  acknowledge, // chosen as the new tail: T_ACK until the old tail is a link
  approach,    // driving into a TAM (told to by a guardian, or unattended)
  in_tam,      // inside a TAM: ID sent, waiting for the feedback
  exit,        // turning round in the TAM and driving out
  inhibited,   // another runner is using the task nearby: clear the way
  leave,       // inhibited and chose to leave the area: random walk
};
const char* runner_mode_name(RunnerMode m);

class Mark1Controller final : public hal::Controller {
 public:
  // Throws std::invalid_argument if `p` is out of range (p.tasks not 3..7,
  // a negative time or distance, a probability outside [0, 1]).
  Mark1Controller(const hal::RobotDevices& dev, const Mark1Params& p = {});
  ~Mark1Controller() override;
  void step() override;

  // Introspection for tests, logs and the chain monitor.
  Role role() const;
  RunnerMode runner_mode() const;
  int count() const;         // runner: CNT, tasks performed right in this sequence
  int condition() const;     // guardian: CND
  bool confident() const;    // guardian: CONF
  int branch() const;        // BRN the robot broadcasts
  int link_number() const;   // LNK_NO
  bool established() const;  // link: frozen; guardian: a branch reached it
  bool chain_complete() const;  // guardian: closed the last branch (BRN = m - 1)
  bool acting_as_tail() const;  // guardian acting as the tail of a new branch
  hal::Colour task_colour() const;  // guardian: colour of the guarded task (off otherwise)

  // Mark II (docs/controller-mark2.md). Guardian: where it is in the
  // election / labelling / search, its label (0 = a, ..., -1 before
  // labelling), whether it elected itself, the search's switches, UPI, M4PI
  // and SOLVED. Runner: the M4PI it follows (-1 none). Tail: contacts with
  // another branch (merging). Meaningless in Mark I.
  enum class Mark2Phase : std::uint8_t { election, labelling, search };
  Variant variant() const;
  Mark2Phase mark2_phase() const;
  int mark2_label() const;
  bool mark2_leader() const;
  long mark2_switches() const;
  int mark2_upi() const;
  int mark2_m4pi() const;
  bool mark2_solved() const;
  int branch_contacts() const;
  // The ring state the robot sends (Mark II guardians, links and tails):
  // valid = false while a link has heard nothing from its predecessor.
  struct RingState {
    bool valid = false;
    bool elect = true;
    int m4pi = 0;
    bool solved = false;
    int source_id = 0;
  };
  RingState mark2_ring_state() const;

  struct State;  // the whole state machine (mark1_state.hpp)

 private:
  std::unique_ptr<State> s_;
};

}  // namespace tsswarm::controller
