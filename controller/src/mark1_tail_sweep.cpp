// The tail's search for the next guardian (§3.3 Tail, Fig 3.10): when nobody
// joins for a while the branch is taken to be stuck on a wall and the tail
// sweeps it anticlockwise round its guardian, with pauses. The options of
// docs/controller-mark1.md ("Tail sweep") refine when and how fast it sweeps.
#include <algorithm>
#include <cmath>

#include "mark1_state.hpp"

namespace tsswarm::controller {

namespace {
constexpr double kSweepMinProgressRad = 0.05;  // a move phase that turns the branch less than this (0.75 cm at 15 cm) made no headway
}  // namespace

// A guardian this branch may close on: not yet in the chain (Mark II: that no
// branch has reached yet, other than our own branch's origin).
bool Mark1Controller::State::unreached_guardian(const mark1::Heard& h) const {
  return h.from == Sender::guardian && (mk2 ? (!h.msg.est && h.msg.brn != brn) : !h.msg.chain);
}

// A probe met an obstacle (or the clearance of a booth): the branch really
// is blocked; sweep, and probe again after p.tail_probe_every_s.
void Mark1Controller::State::tail_probe_blocked() {
  if (!probing) return;
  probing = false;
  sweeping = true;
  sweeping_since = now;
  sweep_phase_t = now;
}

// Speed of the tail's own search motion this step, cm/s.
double Mark1Controller::State::tail_sweep_speed() const {
  return probing ? p.link_speed_cm_s : p.tail_sweep_speed_cm_s;
}

// The tail's search motion, given its predecessor as the camera sees it and
// whether it stands at the target spacing. Sets `v` (body frame) and returns
// true while the tail is moving on its own account (no T_DIR is offered then).
bool Mark1Controller::State::tail_motion(const mark1::Seen* pred, bool in_place, V2& v) {
  if (!pred || tres_id >= 0) {  // nothing to sweep round, or a runner on its way
    sweep_tracking = false;
    probing = false;
    return false;
  }
  const V2 out = pred->pos * (-1.0 / std::max(pred->distance_cm, 1.0));  // predecessor -> tail, unit
  const bool timed_out = now - last_join_t > p.tail_join_timeout_s;

  // With p.tail_probe_cm, "nobody joined" is not taken to mean "blocked": the
  // tail first drives out along the branch to feel for the wall with its
  // proximity sensors. Open space: back to its place, wait for runners.
  // Except when it hears a guardian it could close on: that one is within
  // the RAB's range, and sweeping may well bring the tail to it.
  const bool probe = p.tail_probe_cm > 0 &&
                     !(p.tail_probe_unless_guardian &&
                       std::any_of(per.heard.begin(), per.heard.end(),
                                   [&](const mark1::Heard& h) { return unreached_guardian(h); }));
  if (!probe) {
    probing = false;
  } else {
    if (probing) {
      if (dot(proximity_vector(), out) > p.avoid_threshold) {
        tail_probe_blocked();
      } else if (now >= probe_until) {
        probing = false;
        last_join_t = now;  // nothing in the way: wait another timeout
        return false;
      } else {
        v = out;
        return true;
      }
    } else if (sweeping && now - sweeping_since > p.tail_probe_every_s) {
      sweeping = false;  // has the sweep cleared the wall? probe again
    }
    if (!sweeping) {
      sweep_tracking = false;
      if (in_place && timed_out) {
        probing = true;
        probe_until = now + p.tail_probe_cm / p.link_speed_cm_s;  // link_speed_cm_s > 0 (validated)
        v = out;
      }
      return probing;
    }
  }
  if (!in_place || !timed_out) {
    sweep_tracking = false;
    return false;
  }

  // Sweep anticlockwise round the predecessor, with pauses for the links to
  // align. With tail_sweep_reverse, a sweep that makes no headway for two
  // move phases in a row (stuck in a corner, against a TAM or another
  // branch) reverses; progress is the turn of the direction predecessor ->
  // tail in the odometry frame.
  const double period = p.tail_sweep_move_s + p.tail_sweep_pause_s;
  const double sweep_at = period > 0 ? std::fmod(now - sweep_phase_t, period) : 0.0;
  const double around = mark1::wrap_pi(odo_heading + pred->angle_rad + mark1::kPi);
  if (sweep_at < p.tail_sweep_move_s) {
    v = mark1::rot90_ccw(out) * sweep_sign;
    if (!sweep_tracking) {
      sweep_tracking = true;
      sweep_start_around = around;
    }
    return true;
  }
  if (sweep_tracking) {  // the first pause step: how far did it get?
    sweep_tracking = false;
    const double progress = mark1::wrap_pi(around - sweep_start_around) * sweep_sign;
    sweep_stalls = progress < kSweepMinProgressRad ? sweep_stalls + 1 : 0;
    if (p.tail_sweep_reverse && sweep_stalls >= 2) {
      sweep_sign = -sweep_sign;
      sweep_stalls = 0;
    }
  }
  return false;
}

}  // namespace tsswarm::controller
