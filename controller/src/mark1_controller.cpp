#include "tsswarm/controller/mark1_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mark1_state.hpp"

namespace tsswarm::controller {

const char* role_name(Role r) {
  switch (r) {
    case Role::runner: return "runner";
    case Role::guardian: return "guardian";
    case Role::link: return "link";
    case Role::tail: return "tail";
  }
  return "?";
}

const char* runner_mode_name(RunnerMode m) {
  switch (m) {
    case RunnerMode::explore: return "explore";
    case RunnerMode::request: return "request";
    case RunnerMode::acknowledge: return "acknowledge";
    case RunnerMode::approach: return "approach";
    case RunnerMode::in_tam: return "in_tam";
    case RunnerMode::exit: return "exit";
    case RunnerMode::inhibited: return "inhibited";
    case RunnerMode::leave: return "leave";
  }
  return "?";
}

namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("Mark I parameters: ") + what);
}

void validate(const Mark1Params& p) {
  require(p.tasks >= 3 && p.tasks <= mark1::kMaxCnd, "tasks (m) must be 3..7");
  require(p.variant != Variant::mark2 || p.tasks <= mark1::kMaxTag + 1,
          "Mark II sequences 3 or 4 tasks (the link message's 2-bit branch tag tells 4 branches apart)");
  require(p.branch_contact_cm >= 0, "branch_contact_cm must be >= 0");
  require(p.max_branch_links >= 0 && p.max_branch_links <= mark1::kMaxLinkNo,
          "max_branch_links must be 0..31 (0 = no limit; link numbers wrap after 31)");
  require(p.speed_cm_s > 0 && p.speed_cm_s <= hal::kMaxWheelSpeedCmS, "speed_cm_s must be in (0, 12.9]");
  require(p.turn_speed_cm_s > 0 && p.turn_speed_cm_s <= hal::kMaxWheelSpeedCmS, "turn_speed_cm_s must be in (0, 12.9]");
  require(p.link_speed_cm_s > 0 && p.link_speed_cm_s <= hal::kMaxWheelSpeedCmS, "link_speed_cm_s must be in (0, 12.9]");
  require(p.tail_sweep_speed_cm_s > 0 && p.tail_sweep_speed_cm_s <= hal::kMaxWheelSpeedCmS,
          "tail_sweep_speed_cm_s must be in (0, 12.9]");
  require(p.walk_turn_probability >= 0 && p.walk_turn_probability <= 1, "walk_turn_probability must be in [0, 1]");
  require(p.inhibition_leave_probability >= 0 && p.inhibition_leave_probability <= 1,
          "inhibition_leave_probability must be in [0, 1]");
  require(p.walk_max_turn_steps >= 1, "walk_max_turn_steps must be >= 1");
  for (double v : {p.follow_distance_cm, p.link_spacing_cm, p.guardian_exit_cm, p.task_entry_cm,
                   p.guardian_detect_cm, p.inhibition_range_cm})
    require(v > 0, "distances must be > 0");
  for (double v : {p.link_spacing_tolerance_cm, p.link_alignment_tolerance_deg, p.tail_join_timeout_s,
                   p.tail_sweep_move_s, p.tail_sweep_pause_s, p.t_res_timeout_s, p.g_ntf_s, p.inhibition_timeout_s,
                   p.follow_gain, p.avoid_threshold, p.link_alignment_stop_deg, p.link_reach_unseen_s,
                   p.link_keep_predecessor_s, p.link_spacing_stop_cm,
                   p.tail_probe_cm, p.tail_probe_every_s})
    require(v >= 0, "tolerances, gains and times must be >= 0");
}

}  // namespace

Mark1Controller::State::State(const hal::RobotDevices& d, const Mark1Params& params)
    : dev(d),
      p(params),
      mk2(params.variant == Variant::mark2),
      layout(mk2 ? mark1::Layout::mark2 : mark1::Layout::mark1) {
  per.layout = layout;
}

Mark1Controller::Mark1Controller(const hal::RobotDevices& dev, const Mark1Params& p) {
  validate(p);
  s_ = std::make_unique<State>(dev, p);
}

Mark1Controller::~Mark1Controller() = default;

void Mark1Controller::step() { s_->step(); }

Role Mark1Controller::role() const { return s_->role; }
RunnerMode Mark1Controller::runner_mode() const { return s_->mode; }
int Mark1Controller::count() const { return s_->cnt; }
int Mark1Controller::condition() const { return s_->cnd; }
bool Mark1Controller::confident() const { return s_->conf; }
int Mark1Controller::branch() const { return s_->brn; }
int Mark1Controller::link_number() const { return s_->link_no; }
bool Mark1Controller::established() const { return s_->role == Role::guardian ? s_->g_est : s_->est; }
bool Mark1Controller::chain_complete() const { return s_->complete; }
bool Mark1Controller::acting_as_tail() const { return s_->g_tail; }
Variant Mark1Controller::variant() const { return s_->p.variant; }
Mark1Controller::Mark2Phase Mark1Controller::mark2_phase() const { return s_->phase; }
int Mark1Controller::mark2_label() const { return s_->label; }
bool Mark1Controller::mark2_leader() const { return s_->leader; }
long Mark1Controller::mark2_switches() const { return s_->search ? s_->search->switches() : 0; }
int Mark1Controller::mark2_upi() const { return s_->search ? s_->search->upi() : -1; }
int Mark1Controller::mark2_m4pi() const {
  if (s_->role == Role::runner) return s_->rs.m4pi;
  return s_->search ? s_->search->m4pi() : -1;
}
bool Mark1Controller::mark2_solved() const { return s_->search && s_->search->solved(); }
int Mark1Controller::branch_contacts() const { return s_->contacts; }
Mark1Controller::RingState Mark1Controller::mark2_ring_state() const {
  if (!s_->mk2 || s_->role == Role::runner) return {};
  if (s_->role == Role::guardian) {
    const auto m = s_->guardian_ring_message();
    return {true, m.elect, m.m4pi, m.solved, m.source_id};
  }
  return {s_->relay.valid, s_->relay.elect, s_->relay.m4pi, s_->relay.solved, s_->relay.source_id};
}
hal::Colour Mark1Controller::task_colour() const {
  return s_->role == Role::guardian ? mark1::colour_from_code(s_->colour) : hal::Colour::off;
}

// ---------------------------------------------------------------- the step

void Mark1Controller::State::step() {
  sense();
  wl = wr = 0;
  out_all.reset();
  out_dir.reset();
  dir_emitter = -1;
  switch (role) {
    case Role::runner: runner_step(); break;
    case Role::guardian: mk2 ? guardian_step_mark2() : guardian_step(); break;
    case Role::link: link_step(); break;
    case Role::tail: tail_step(); break;
  }
  act();
}

void Mark1Controller::State::sense() {
  // Heading by odometry: what the wheels were told last step (steppers).
  const auto cmd = dev.wheels.commanded_cm_s();
  odo_heading = mark1::wrap_pi(odo_heading + (cmd.right_cm_s - cmd.left_cm_s) / hal::kAxleLengthCm * dev.clock.period_s());
  now = dev.clock.time_s();
  prox = dev.proximity.read();
  per.update(dev.rab_rx.packets(), dev.camera.blobs());
}

void Mark1Controller::State::act() {
  dev.wheels.set_speed_cm_s(wl, wr);
  hal::Colour led = hal::Colour::off;
  switch (role) {
    case Role::runner: led = hal::Colour::off; break;
    case Role::guardian: led = hal::Colour::cyan; break;
    case Role::link: led = hal::Colour::yellow; break;
    case Role::tail: led = hal::Colour::magenta; break;
  }
  dev.rgb_leds.set_all(led);
  if (!out_all) {
    dev.rab_tx.silence();
    return;
  }
  const auto all = mark1::encode(*out_all, layout);
  if (out_dir && dir_emitter >= 0) {
    const auto dir = mark1::encode(*out_dir, layout);
    for (int e = 0; e < hal::kRabEmitterCount; ++e) dev.rab_tx.send_on(e, e == dir_emitter ? dir : all);
  } else {
    dev.rab_tx.send_all(all);
  }
}

// ---------------------------------------------------------------- motion

V2 Mark1Controller::State::proximity_vector() const {
  V2 v;
  for (const auto& r : prox) v = v + V2::polar(r.value, r.angle_rad);
  return v;
}

bool Mark1Controller::State::obstacle_ahead(double threshold) const {
  const V2 v = proximity_vector();
  return v.norm() > threshold && v.x > 0;
}

void Mark1Controller::State::drive_heading(double heading_rad, double speed) {
  const double e = mark1::wrap_pi(heading_rad);
  const double turn = std::clamp(5.0 * e, -2.0 * p.turn_speed_cm_s, 2.0 * p.turn_speed_cm_s) / 2.0;
  const double fwd = std::abs(e) > 1.2 ? 0.0 : speed * std::cos(e);
  wl = fwd - turn;
  wr = fwd + turn;
}

void Mark1Controller::State::move_vector(V2 v, double speed) {
  if (v.norm() < 1e-9) return stop();
  double e = v.angle();
  double sign = 1;
  if (std::abs(e) > mark1::kPi / 2) {  // closer to drive backwards
    e = mark1::wrap_pi(e - mark1::kPi);
    sign = -1;
  }
  const double turn = std::clamp(4.0 * e, -p.turn_speed_cm_s, p.turn_speed_cm_s);
  const double fwd = std::abs(e) > 0.6 ? 0.0 : sign * speed * std::cos(e);
  wl = fwd - turn;
  wr = fwd + turn;
}

void Mark1Controller::State::spin(double sign, double speed) {
  wl = -sign * speed;
  wr = sign * speed;
}

void Mark1Controller::State::random_walk() {
  const V2 obs = proximity_vector();
  if (obs.norm() > p.avoid_threshold && obs.x > 0) {
    walk_turn_steps = 0;
    spin(obs.y > 0 ? -1.0 : 1.0, p.turn_speed_cm_s);
    return;
  }
  if (walk_turn_steps > 0) {
    --walk_turn_steps;
    spin(walk_turn_sign, p.turn_speed_cm_s);
    return;
  }
  if (dev.random.bernoulli(p.walk_turn_probability)) {
    walk_turn_steps = static_cast<int>(dev.random.below(static_cast<std::uint32_t>(p.walk_max_turn_steps)));
    walk_turn_sign = dev.random.bernoulli(0.5) ? 1 : -1;
    spin(walk_turn_sign, p.turn_speed_cm_s);
    return;
  }
  wl = wr = p.speed_cm_s;
}

// Follows the chain with it on the left (Fig 3.13): reference point = the one
// chain member seen, or the foot of the perpendicular onto the line through
// the two nearest. Returns false if no chain member is seen.
bool Mark1Controller::State::follow_chain(int ignore_id) {
  (void)ignore_id;
  const mark1::Seen* a = nullptr;
  const mark1::Seen* b = nullptr;
  for (const auto& s : per.robots) {
    if (!per.is_chain_colour(s.colour)) continue;
    // An isolated guardian is not part of the chain: runners do not circle it.
    if (s.heard >= 0 && per.heard[static_cast<std::size_t>(s.heard)].from == mark1::Sender::guardian &&
        !per.heard[static_cast<std::size_t>(s.heard)].msg.chain)
      continue;
    if (!a) a = &s;
    else if (!b) {
      b = &s;
      break;
    }
  }
  if (!a) return false;
  V2 ref = a->pos;
  if (b) {
    const V2 ab = b->pos - a->pos;
    const double l2 = dot(ab, ab);
    if (l2 > 1.0) {
      const double t = -dot(a->pos, ab) / l2;
      ref = a->pos + ab * t;
    }
  }
  const double d = ref.norm();
  if (d < 1e-6) return false;
  const V2 u = ref * (1.0 / d);
  const V2 tangent = mark1::rot90_cw(u);  // keeps the reference point on the left
  const double err = std::clamp((d - p.follow_distance_cm) * p.follow_gain, -1.5, 1.5);
  const V2 dir = tangent + u * err;
  // Obstacles (walls, runners) in front: turn away, keep the chain side.
  const V2 obs = proximity_vector();
  if (obs.norm() > p.avoid_threshold && obs.x > 0.5 * obs.norm()) {
    if (blocked_since < 0) blocked_since = now;
    spin(obs.y > 0 ? -1.0 : 1.0, p.turn_speed_cm_s);
    return true;
  }
  if (obs.norm() <= p.avoid_threshold) blocked_since = -1;
  drive_heading(dir.angle(), p.speed_cm_s);
  return true;
}

}  // namespace tsswarm::controller
