// Runner (thesis §3.3 Runner, Fig 3.11-3.13): random walk, chain following,
// the runner's side of the G and T protocols, task execution, inhibition.
#include <algorithm>
#include <cmath>

#include "mark1_state.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::controller {

namespace {
constexpr double kGuardianContactCm = 20.0;  // a G_ADV this close is "reaching the guardian"
constexpr double kTdirRangeCm = 25.0;        // T_DIR farther than this is not for us
constexpr double kTdirMinCm = 12.0;          // nearer than this we would join too close
constexpr double kUnattendedClearCm = 30.0;  // no cyan robot this close to the TAM
constexpr double kGuardedMemoryS = 5.0;      // a G_ADV with a colour marks it guarded this long
constexpr double kApproachS = 30.0;     // a guided entry that takes longer is abandoned
constexpr double kMouthPointCm = 14.0;  // the point in front of the mouth, from the LED
constexpr double kGiveUpS = 30.0;    // a task we failed to enter is left alone this long
constexpr double kScanRadiusCm = 17.0;  // circle an unattended TAM's LED at this distance
constexpr double kJamS = 3.0;        // blocked this long while following -> leave
constexpr double kJamLeaveS = 6.0;        // ... for this long
constexpr double kClearTamCm = 28.0;       // keep this far from a TAM in use
constexpr double kExitTimeoutS = 120.0;  // give up waiting for the way out
constexpr int kMaxTries = 5;              // entry attempts at an unguarded TAM
}  // namespace

void Mark1Controller::State::start_exit() {
  exit_driven_cm = 0;
  exit_aligned = false;
}

// Starts driving into the TAM of colour `code`: guided by guardian `guardian`,
// or (guardian < 0) an unattended one that we will guard.
void Mark1Controller::State::start_approach(std::uint8_t code, int guardian) {
  approach_unattended = guardian < 0;
  approach_guardian = guardian;
  approach_colour = code;
  tam_seen_t = now;
  scan_since = now;
  scan_phase = 0;
  approach_tries = 0;
  backoff_until = 0;
  axis_known = false;
  feedback.reset();
  tam_verdict.reset();
  heard_working = false;
  set_mode(RunnerMode::approach);
  approach_step();
}

void Mark1Controller::State::set_mode(RunnerMode m) {
  mode = m;
  mode_since = now;
}

Message Mark1Controller::State::runner_message() const {
  Message m;
  m.id = dev.robot_id;
  return m;
}

void Mark1Controller::State::runner_step() {
  switch (mode) {
    case RunnerMode::request: return request_step();
    case RunnerMode::acknowledge: return acknowledge_step();
    case RunnerMode::approach: return approach_step();
    case RunnerMode::in_tam: return in_tam_step();
    case RunnerMode::exit: return exit_step();
    case RunnerMode::inhibited:
    case RunnerMode::leave:
    case RunnerMode::explore: break;
  }
  explore();
}

// ---------------------------------------------------------------- explore

void Mark1Controller::State::explore() {
  // Notify the guardian of the last task while revolving around it.
  if (ntf_pending) {
    if (now < ntf_until) {
      Message m = runner_message();
      m.dir_feed = ntf_feed;
      m.colour = ntf_colour;  // addressed to the guardian of that task
      if (mk2) {  // SEQ_NTF: the verdict on the candidate we tested
        m.seq_ntf = true;
        m.m4pi = static_cast<std::uint8_t>(ntf_m4pi);
      } else {
        m.cnd_cnt = static_cast<std::uint8_t>(ntf_cnt);
      }
      out_all = m;
    } else {
      ntf_pending = false;
    }
  }
  // A task is taken while its guardian advertises it, or while a runner
  // announces (INH) that it is using it.
  for (const auto& h : per.heard)
    if ((h.from == Sender::guardian || (h.from == Sender::runner && h.msg.inh)) && h.msg.colour != 0)
      guarded_t[h.msg.colour] = now;
  // Forget the guardian we dealt with once we are away from it.
  if (ignore_guardian >= 0) {
    for (const auto& h : per.heard)
      if (h.from == Sender::guardian && h.msg.id == ignore_guardian && !h.msg.inh && h.range_cm < 40.0)
        ignore_until = std::max(ignore_until, now + 8.0);
    if (now > ignore_until) ignore_guardian = -1;
  }

  // A runner is using a task right next to us: clear its mouth.
  for (const auto& h : per.heard) {
    if (h.from != Sender::runner || !h.msg.inh || h.msg.id == dev.robot_id) continue;
    const hal::Colour c = mark1::colour_from_code(h.msg.colour);
    for (const auto& t : per.tams)
      if (t.colour == c && t.distance_cm < kClearTamCm) return move_vector(t.pos * -1.0, p.speed_cm_s);
  }
  if (mode == RunnerMode::leave) {
    if (now >= leave_until) set_mode(RunnerMode::explore);
    else return random_walk();
  }
  if (consider_inhibition()) return;
  if (mode == RunnerMode::inhibited) set_mode(RunnerMode::explore);
  if (consider_tail_join()) return;
  if (consider_guardians()) return;
  if (consider_unattended_task()) return;
  // Stuck in traffic along the chain: walk off for a while.
  if (blocked_since >= 0 && now - blocked_since > kJamS) {
    blocked_since = -1;
    set_mode(RunnerMode::leave);
    leave_until = now + kJamLeaveS;
    return random_walk();
  }
  if (!follow_chain(ignore_guardian)) random_walk();
}

bool Mark1Controller::State::consider_inhibition() {
  // A guardian's echo of another runner's INH, from a guardian seen nearby.
  bool heard_inh = false;
  for (const auto& h : per.heard)
    if (h.from == Sender::guardian && h.msg.inh && h.msg.id != dev.robot_id && h.seen &&
        h.range_cm <= p.inhibition_range_cm)
      heard_inh = true;
  if (heard_inh) inhibit_heard_t = now;
  if (mode == RunnerMode::inhibited) {
    if (now - inhibit_heard_t > p.inhibition_timeout_s) return false;
    // Clear the way in front of the task: back away from a TAM that is near.
    if (!per.tams.empty() && per.tams.front().distance_cm < 30.0)
      move_vector(per.tams.front().pos * -1.0, 0.5 * p.speed_cm_s);
    else
      stop();
    return true;
  }
  if (!heard_inh) return false;
  if (dev.random.bernoulli(p.inhibition_leave_probability)) {
    set_mode(RunnerMode::leave);
    leave_until = now + 2.0 * p.inhibition_timeout_s;
    random_walk();
  } else {
    set_mode(RunnerMode::inhibited);
    stop();
  }
  return true;
}

bool Mark1Controller::State::consider_tail_join() {
  if (now < ignore_tdir_until) return false;
  for (const auto& h : per.heard) {
    const bool from_tail = h.from == Sender::tail || (h.from == Sender::guardian && h.msg.tail);
    if (!from_tail || !h.msg.dir_feed || h.msg.req_res || !h.seen || h.range_cm > kTdirRangeCm || h.range_cm < kTdirMinCm) continue;
    tail_id = h.msg.id;
    tail_brn = h.msg.brn;
    tail_link_no = h.msg.link_no;
    set_mode(RunnerMode::request);
    request_step();
    return true;
  }
  return false;
}

bool Mark1Controller::State::consider_guardians() {
  for (const auto& h : per.heard) {
    if (h.from != Sender::guardian || !h.seen || h.range_cm > kGuardianContactCm) continue;
    // Mark II: every guardian of the search we pass tells us of a switch
    // (restart from CNT = 0), even the one we have just dealt with.
    bool perform = false;
    if (mk2) {
      if (h.msg.elect) continue;  // no search yet: nothing to do here
      perform = rs.at_guardian(h.msg.m4pi, h.msg.cnd_cnt) == mark2::RunnerSearch::Visit::perform;
      cnt = rs.cnt;
    }
    if (h.msg.id == ignore_guardian || h.msg.inh) continue;
    const int cnd_g = h.msg.cnd_cnt;
    if (!mk2) perform = (h.msg.conf && cnd_g == cnt) || (!h.msg.conf && cnd_g <= cnt);
    if (!perform) {
      // Skip: revolve around it (follow) and leave it be.
      ignore_guardian = h.msg.id;
      ignore_until = now + 8.0;
      return false;
    }
    const hal::Colour c = mark1::colour_from_code(h.msg.colour);
    for (const auto& t : per.tams)
      if (t.colour == c && t.distance_cm < 60.0) {
        start_approach(h.msg.colour, h.msg.id);
        return true;
      }
    return false;  // the TAM is not in sight yet: keep following
  }
  return false;
}

bool Mark1Controller::State::consider_unattended_task() {
  for (const auto& t : per.tams) {
    if (t.distance_cm > p.task_entry_cm) break;
    const std::uint8_t code = mark1::colour_code(t.colour);
    if (code == 0 || now - guarded_t[code] < kGuardedMemoryS || now < busy_until[code]) continue;
    bool guarded = false;
    for (const auto& s : per.robots)
      if (s.colour == hal::Colour::cyan && (s.pos - t.pos).norm() < kUnattendedClearCm) guarded = true;
    if (guarded) continue;
    start_approach(code, -1);
    return true;
  }
  return false;
}

// ---------------------------------------------------------------- T protocol

void Mark1Controller::State::request_step() {
  stop();
  for (const auto& h : per.heard) {
    const bool from_tail = h.from == Sender::tail || (h.from == Sender::guardian && h.msg.tail);
    // The T_RES of the tail we asked (it carries that tail's BRN and LNK_NO).
    if (!from_tail || !h.msg.req_res || h.msg.brn != tail_brn || h.msg.link_no != tail_link_no) continue;
    if (h.msg.id == dev.robot_id) {
      join_brn = h.msg.brn;
      join_link_no = mark1::next_link_no(h.msg.link_no);
      set_mode(RunnerMode::acknowledge);
      return acknowledge_step();
    }
    // Another runner was chosen: our request expires, move on.
    ignore_tdir_until = now + 6.0;
    set_mode(RunnerMode::explore);
    return explore();
  }
  if (now - mode_since > p.t_res_timeout_s + 1.0) {
    ignore_tdir_until = now + 3.0;
    set_mode(RunnerMode::explore);
    return explore();
  }
  Message m = runner_message();
  m.req_res = true;
  out_all = m;
}

void Mark1Controller::State::acknowledge_step() {
  stop();
  // The old tail is our predecessor: done when it speaks as a link (or, for
  // the first link of a branch, when its guardian stops acting as tail).
  // LNK_NO counts modulo 31: after link 31 comes link 1 again, whose
  // predecessor is that link, not the guardian (tail_link_no tells which).
  for (const auto& h : per.heard) {
    const bool old_tail_now_link =
        tail_link_no == 0 ? (h.from == Sender::guardian && h.msg.chain && h.msg.brn == join_brn && !h.msg.tail)
                          : (h.from == Sender::link && h.msg.brn == join_brn &&
                             h.msg.link_no == mark1::prev_link_no(join_link_no));
    if (old_tail_now_link && h.range_cm < 45.0) {
      role = Role::tail;
      brn = join_brn;
      link_no = join_link_no;
      est = false;
      last_join_t = now;
      tres_id = -1;
      closing = false;
      sweep_phase_t = now;
      probing = sweeping = false;
      out_all = chain_message();
      return;
    }
  }
  if (now - mode_since > p.t_res_timeout_s + 2.0) {
    ignore_tdir_until = now + 6.0;
    set_mode(RunnerMode::explore);
    return explore();
  }
  Message m = runner_message();
  m.tail = true;  // T_ACK
  // Mark II: several tails recruit at once, and two may answer the same
  // T_REQ; the T_ACK names the branch joined (COLOR = tag + 1) so that only
  // that branch's tail hands over.
  if (mk2) m.colour = static_cast<std::uint8_t>(join_brn + 1u);
  out_all = m;
}

// ---------------------------------------------------------------- tasks

void Mark1Controller::State::approach_step() {
  Message inh = runner_message();
  inh.inh = true;
  inh.colour = approach_colour;
  out_all = inh;

  for (std::uint8_t b : dev.tam_link.received())
    if (b == TAM_ROBOT_HELLO) {
      entry_heading = odo_heading;
      set_mode(RunnerMode::in_tam);
      return in_tam_step();
    }

  const hal::Colour c = mark1::colour_from_code(approach_colour);
  const mark1::Seen* tam = nullptr;
  for (const auto& t : per.tams)
    if (t.colour == c) {
      tam = &t;
      break;
    }
  const auto give_up = [&] {
    if (approach_unattended) busy_until[approach_colour] = now + kGiveUpS;
    if (approach_guardian >= 0) {
      ignore_guardian = approach_guardian;
      ignore_until = now + 8.0;
    }
    set_mode(RunnerMode::explore);
  };
  if (now < backoff_until) {  // reversing out of a failed entry
    wl = -0.6 * p.speed_cm_s - backoff_turn;
    wr = -0.6 * p.speed_cm_s + backoff_turn;
    return;
  }
  if (!tam) {  // missed by the camera: wait a little
    if (now - tam_seen_t > 3.0) give_up();
    else stop();
    return;
  }
  tam_seen_t = now;
  if (approach_unattended) {
    // Someone else got there first: the task has a guardian now, or another
    // runner is taking it (the lower ID keeps it, so exactly one goes on).
    for (const auto& h : per.heard) {
      if (h.msg.colour != approach_colour) continue;
      const bool guarded = h.from == Sender::guardian;
      const bool rival = h.from == Sender::runner && h.msg.inh && h.msg.id < dev.robot_id;
      if (guarded || rival) return give_up();
    }
    if (!unattended_entry(*tam)) give_up();
    return;
  }
  if (now - mode_since > kApproachS) return give_up();
  guided_entry(*tam);
}

// Entering a guarded TAM: the guardian stands on the booth's axis (it drove
// straight out of it), so the line guardian -> LED is the way in. The axis is
// kept in the odometry frame, so a step without the guardian's message (loss)
// changes nothing. Go to a point on the axis in front of the mouth (round the
// guardian if it is in the way), face the LED, drive straight in.
void Mark1Controller::State::guided_entry(const mark1::Seen& tam) {
  for (const auto& h : per.heard)
    if (h.from == Sender::guardian && h.msg.id == approach_guardian && h.seen) {
      const V2 ax = h.pos - tam.pos;
      if (ax.norm() > 8.0 && scan_phase == 0) {
        axis_odo = mark1::wrap_pi(ax.angle() + odo_heading);
        axis_known = true;
        guardian_pos = h.pos;
        guardian_seen_t = now;
      }
    }
  const double speed = tam.distance_cm < 20.0 ? 0.5 * p.speed_cm_s : p.speed_cm_s;
  if (scan_phase == 4 || !axis_known) {  // final: straight at the LED
    if (tam.distance_cm < 8.0) {
      wl = wr = 0.5 * p.speed_cm_s;
      return;
    }
    if (std::abs(tam.angle_rad) > 0.1)
      return spin(tam.angle_rad > 0 ? 1.0 : -1.0, std::min(p.turn_speed_cm_s, 1.0 + 8.0 * std::abs(tam.angle_rad)));
    return drive_heading(tam.angle_rad, 0.5 * p.speed_cm_s);
  }
  const V2 axis = V2::polar(1.0, axis_odo - odo_heading);
  const V2 rel = tam.pos * -1.0;  // robot relative to the LED
  const double along = dot(rel, axis);
  const double lateral = dot(rel, mark1::rot90_ccw(axis));
  const V2 w = tam.pos + axis * kMouthPointCm;
  if (w.norm() < 2.5 || (along > 0 && along < kMouthPointCm + 3.0 && std::abs(lateral) < 2.0)) {
    scan_phase = 4;
    return stop();
  }
  V2 target = w;
  if (now - guardian_seen_t < 2.0) {
    // The guardian blocks the straight path to w if we are behind it.
    const V2 g = guardian_pos;
    const double lw2 = dot(w, w);
    const double tg = lw2 > 1e-6 ? std::clamp(dot(g, w) / lw2, 0.0, 1.0) : 0.0;
    if ((w * tg - g).norm() < 9.0) {
      const V2 side = mark1::rot90_ccw(axis) * (lateral >= 0 ? 1.0 : -1.0);
      target = g + side * 13.0;
    }
  }
  drive_heading(target.angle(), speed);
}

// Entering a TAM nobody guards: the opening faces the arena, so circling the
// LED at a fixed distance is blocked by the arena wall on both sides of it;
// the opening is half-way between the two blocked directions. Returns false
// when the attempt should be abandoned.
bool Mark1Controller::State::unattended_entry(const mark1::Seen& tam) {
  const double from_led = mark1::wrap_pi(odo_heading + tam.angle_rad + mark1::kPi);
  const double d = tam.distance_cm;
  const bool blocked = std::max(prox[0].value, prox[7].value) > 0.2 || std::max(prox[1].value, prox[6].value) > 0.35;
  // Circle with the LED on the left (sign +1, CW around it) or on the right
  // (sign -1, CCW), holding distance R.
  const auto circle = [&](double sign) {
    const V2 u = tam.pos * (1.0 / std::max(d, 1.0));
    const V2 tangent = sign > 0 ? mark1::rot90_cw(u) : mark1::rot90_ccw(u);
    const double err = std::clamp((d - kScanRadiusCm) * 0.15, -1.0, 1.0);
    drive_heading((tangent + u * err).angle(), 0.6 * p.speed_cm_s);
  };
  if (now - scan_since > 90.0) return false;
  switch (scan_phase) {
    case 0:  // go near
      if (d <= kScanRadiusCm + 2.0 || (blocked && d < 30.0)) {
        scan_phase = 1;
        mode_since = now;
        return true;
      }
      drive_heading(tam.angle_rad, p.speed_cm_s);
      return true;
    case 1:  // circle CCW around the LED until blocked
      if ((blocked && now - mode_since > 1.0) || now - mode_since > 25.0) {
        scan_a = from_led;
        scan_phase = 2;
        mode_since = now;
        return true;
      }
      circle(-1.0);
      return true;
    case 2:  // and CW until blocked
      if ((blocked && now - mode_since > 2.0) || now - mode_since > 40.0) {
        scan_b = from_led;
        // The opening is on the arc from b CCW to a.
        const double arc = std::fmod(scan_a - scan_b + 4 * mark1::kPi, 2 * mark1::kPi);
        scan_mid = mark1::wrap_pi(scan_b + arc / 2);
        scan_phase = 3;
        mode_since = now;
        return true;
      }
      circle(1.0);
      return true;
    case 3: {  // back CCW to the middle of the arc
      const double left = mark1::wrap_pi(scan_mid - from_led);
      if (std::abs(left) < 0.06 || now - mode_since > 25.0) {
        scan_phase = 4;
        mode_since = now;
        return true;
      }
      circle(left > 0 ? -1.0 : 1.0);
      return true;
    }
    default: {  // face the LED and drive straight in
      if (now - mode_since > 20.0) {
        scan_phase = 0;
        if (++approach_tries >= kMaxTries) return false;
        backoff_until = now + 2.0;
        backoff_turn = 0;
        return true;
      }
      if (d < 8.0) {
        wl = wr = 0.5 * p.speed_cm_s;
        return true;
      }
      if (std::abs(tam.angle_rad) > 0.08) {
        spin(tam.angle_rad > 0 ? 1.0 : -1.0, std::min(p.turn_speed_cm_s, 1.0 + 8.0 * std::abs(tam.angle_rad)));
        return true;
      }
      drive_heading(tam.angle_rad, 0.5 * p.speed_cm_s);
      return true;
    }
  }
}

void Mark1Controller::State::in_tam_step() {
  Message inh = runner_message();
  inh.inh = true;
  inh.colour = approach_colour;
  out_all = inh;
  stop();
  bool fresh = false;
  for (std::uint8_t b : dev.tam_link.received()) {
    fresh = true;
    if (b == TAM_ROBOT_RIGHT) feedback = true;
    else if (b == TAM_ROBOT_WRONG) feedback = false;
    if (mk2) {
      // Mark II: DONE after the first m - 1 tasks of an attempt, the verdict
      // after the m-th; the booth wants our CNT once it is WORKING.
      if (b == TAM_ROBOT_DONE) feedback = true;
      if (b == TAM_ROBOT_DONE || b == TAM_ROBOT_RIGHT || b == TAM_ROBOT_WRONG) tam_verdict = b;
      if (b == TAM_ROBOT_WORKING) heard_working = true;
      if (b == TAM_ROBOT_HELLO) heard_working = false;
    }
  }
  if (fresh) mode_since = now;
  if (feedback) {
    start_exit();
    set_mode(RunnerMode::exit);
    return exit_step();
  }
  if (now - mode_since > 3.0) {  // the TAM fell silent: leave without a result
    start_exit();
    set_mode(RunnerMode::exit);
    return exit_step();
  }
  if (mk2 && heard_working)
    dev.tam_link.send_byte(tam_robot_count_byte(dev.robot_id, static_cast<std::uint8_t>(rs.cnt)));
  else
    dev.tam_link.send_byte(dev.robot_id);
}

// Leaving the TAM: the robot drove in straight, so the way out is the
// heading it entered with, turned round (odometry); then straight out.
void Mark1Controller::State::exit_step() {
  Message inh = runner_message();
  inh.inh = true;
  inh.colour = approach_colour;
  out_all = inh;
  const double dt = dev.clock.period_s();
  if (!exit_aligned) {
    const double left = mark1::wrap_pi(entry_heading + mark1::kPi - odo_heading);
    if (std::abs(left) > 0.03 && now - mode_since < 15.0) {
      const double sp = std::min(0.75 * p.turn_speed_cm_s, std::max(0.3, std::abs(left) * hal::kAxleLengthCm / 2.0 / dt));
      return spin(left > 0 ? 1.0 : -1.0, sp);
    }
    exit_aligned = true;
  }
  const double goal = approach_unattended ? p.guardian_exit_cm : 12.0;
  // A new guardian measures how far out it is with the camera: the TAM's LED
  // behind it (odometry alone would count the time spent blocked).
  bool out = exit_driven_cm >= goal;
  if (approach_unattended) {
    const hal::Colour c = mark1::colour_from_code(approach_colour);
    for (const auto& t : per.tams)
      if (t.colour == c) {
        out = t.distance_cm >= p.guardian_exit_cm;
        break;
      }
  }
  if (out || (now - mode_since > kExitTimeoutS)) {
    if (approach_unattended) return become_guardian(feedback.value_or(false));
    if (mk2 && tam_verdict) {
      if (*tam_verdict == TAM_ROBOT_DONE) {
        rs.task_done();
      } else {  // the verdict on the whole sequence: tell the last guardian
        ntf_pending = true;
        ntf_feed = *tam_verdict == TAM_ROBOT_RIGHT;
        ntf_m4pi = rs.m4pi;
        ntf_colour = approach_colour;
        ntf_until = now + p.g_ntf_s;
        rs.verdict();
      }
      cnt = rs.cnt;
    } else if (!mk2 && feedback) {
      ntf_pending = true;
      ntf_feed = *feedback;
      if (*feedback) ++cnt;
      ntf_cnt = cnt;
      ntf_colour = approach_colour;
      ntf_until = now + p.g_ntf_s;
      if (cnt >= p.tasks) cnt = 0;  // a whole sequence: start again
    }
    ignore_guardian = approach_guardian;
    ignore_until = now + 8.0;
    set_mode(RunnerMode::explore);
    return explore();
  }
  // Something in the way (a runner, the guardian): wait for it to clear.
  const double front = std::max({prox[0].value, prox[7].value, 0.5 * prox[1].value, 0.5 * prox[6].value});
  if (front > 0.25 && exit_driven_cm > 10.0) return stop();
  if (exit_driven_cm > goal + 20.0) return stop();  // camera says not out yet: wait
  const double v = 0.6 * p.speed_cm_s;
  exit_driven_cm += v * dt;
  wl = wr = v;
}

void Mark1Controller::State::become_guardian(bool positive) {
  if (mk2) {
    // Mark II: no feedback yet, so no guardian can tell it is first: every
    // guardian starts a branch at once (its tag is its colour - 1) and
    // stands for election with its own ID.
    role = Role::guardian;
    colour = approach_colour;
    cnd = 0;
    conf = false;
    in_chain = true;
    g_est = false;
    g_tail = true;
    complete = false;
    brn = static_cast<std::uint8_t>((colour - 1u) & 0x3u);
    link_no = 0;
    last_join_t = now;
    tres_id = -1;
    phase = Mark2Phase::election;
    elect_max = dev.robot_id;
    leader = false;
    label = -1;
    search.reset();
    in_tag = -1;
    stop();
    return;
  }
  role = Role::guardian;
  cnd = positive ? 0 : 1;
  conf = positive;
  colour = approach_colour;
  in_chain = positive;  // the first guardian is where the chain starts
  g_est = false;
  g_tail = positive;
  complete = false;
  brn = 0;
  link_no = 0;
  last_join_t = now;
  tres_id = -1;
  stop();
}

}  // namespace tsswarm::controller
