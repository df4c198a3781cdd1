// Guardian (§3.3 Guardian, Fig 3.5/3.6), link (Fig 3.7) and tail (Fig 3.9/3.10):
// the chain members and the chain-member side of the G and T protocols.
#include <algorithm>
#include <cmath>

#include "mark1_state.hpp"

namespace tsswarm::controller {

namespace {
constexpr double kNtfMemoryS = 20.0;     // one G_NTF / SEQ_NTF per runner and visit
constexpr double kEchoS = 1.0;           // a guardian echoes an INH this long
constexpr double kCloseTimeoutS = 10.0;   // a handover the guardian does not take is dropped
constexpr double kDegToRad = mark1::kPi / 180.0;
constexpr double kBalancedCm = 1.0;       // a link this near halfway between its two neighbours stops correcting its spacing
}  // namespace

// Links and tails keep out of the space in front of a TAM, so that they never
// block its opening: a unit push away from any TAM LED nearer than
// p.chain_tam_clearance_cm (zero vector otherwise).
V2 Mark1Controller::State::tam_clearance() const {
  V2 v;
  for (const auto& t : per.tams)
    if (t.distance_cm < p.chain_tam_clearance_cm) v = v - t.pos * (1.0 / std::max(t.distance_cm, 1.0));
  return v;
}

Message Mark1Controller::State::chain_message() const {
  Message m;
  m.id = dev.robot_id;
  m.brn = brn;
  m.link_no = link_no;
  m.est = est;
  m.tail = role == Role::tail;
  if (mk2) {
    // The ring state relayed from the predecessor; "nothing yet" before
    // anything was heard (ELECT with M4PI 1, which no guardian sends).
    m.elect = relay.valid ? relay.elect : true;
    m.m4pi = relay.valid ? relay.m4pi : 1;
    m.solved = relay.valid && relay.solved;
    m.source_id = relay.valid ? relay.source_id : 0;
  }
  return m;
}

const Heard* Mark1Controller::State::find_member(std::uint8_t b, std::uint8_t n) const {
  const Heard* best = nullptr;
  for (const auto& h : per.heard) {
    if (h.from != Sender::link && h.from != Sender::tail) continue;
    if (h.msg.brn != b || h.msg.link_no != n) continue;
    if (!best || h.range_cm < best->range_cm) best = &h;
  }
  return best;
}

const Heard* Mark1Controller::State::predecessor() const {
  if (link_no == 1) {  // the guardian that started the branch
    const Heard* best = nullptr;
    for (const auto& h : per.heard)
      if (h.from == Sender::guardian && h.msg.brn == brn && (!best || h.range_cm < best->range_cm))
        best = &h;
    if (best) return best;
    // None in range: a branch longer than 31 links numbers on from 1 again.
  }
  return find_member(brn, mark1::prev_link_no(link_no));
}

const Heard* Mark1Controller::State::successor() const {
  if (const Heard* s = find_member(brn, mark1::next_link_no(link_no))) return s;
  // The guardian that closed the branch.
  for (const auto& h : per.heard) {
    if (h.from != Sender::guardian || h.range_cm >= 40.0) continue;
    if (mk2 ? h.msg.id == closed_on : (h.msg.est && h.msg.brn == brn + 1)) return &h;
  }
  return nullptr;
}

// The tail's side of the T protocol, for a tail and for a guardian acting as
// tail. `m` is the message being built; `dir_bearing` where the next tail
// should stand. Returns true when the role has been handed over.
bool Mark1Controller::State::tail_protocol(Message& m, double dir_bearing, bool offer) {
  if (tres_id >= 0) {
    for (const auto& h : per.heard) {
      if (h.msg.id != tres_id || !h.msg.tail) continue;
      // Mark II: it may have joined another branch (its T_ACK names the
      // branch), and another branch's tail may be answering it too (its
      // T_RES also carries the runner's ID with TAIL set).
      if (mk2 && h.from == Sender::runner && h.msg.colour != brn + 1u) continue;
      if (mk2 && h.from == Sender::tail && (h.msg.brn != brn || h.msg.req_res)) continue;
      if (h.from == Sender::runner || h.from == Sender::tail) return true;  // T_ACK
    }
    if (now <= tres_until) {
      m.req_res = true;  // T_RES for the chosen runner
      m.id = static_cast<std::uint8_t>(tres_id);
      return false;
    }
    tres_id = -1;  // no T_ACK: the runner left; offer again
  }
  // A branch of max_branch_links links recruits no more: its tail only sweeps
  // until it meets the next guardian.
  if (!offer || (p.max_branch_links > 0 && link_no >= p.max_branch_links)) return false;
  for (const auto& h : per.heard) {
    if (h.from != Sender::runner || !h.msg.req_res || h.msg.tail) continue;
    tres_id = h.msg.id;  // first come, first served
    tres_until = now + p.t_res_timeout_s;
    m.req_res = true;
    m.id = h.msg.id;
    return false;
  }
  out_dir = m;
  out_dir->dir_feed = true;
  dir_emitter = hal::rab_emitter_for_bearing(dir_bearing);
  return false;
}

// ---------------------------------------------------------------- guardian

bool Mark1Controller::State::first_report(std::uint8_t runner_id) {
  for (const auto& [id, t] : ntf_done)
    if (id == runner_id && now - t < kNtfMemoryS) return false;
  ntf_done.emplace_back(runner_id, now);
  return true;
}

void Mark1Controller::State::prune_reports() {
  std::erase_if(ntf_done, [&](const auto& e) { return now - e.second > kNtfMemoryS; });
}

void Mark1Controller::State::hear_inhibition_requests() {
  for (const auto& h : per.heard)
    if (h.from == Sender::runner && h.msg.inh && h.msg.colour == colour) {
      echo_id = h.msg.id;
      echo_until = now + kEchoS;
    }
}

bool Mark1Controller::State::guardian_tail_step(Message& m) {
  if (!g_tail) return false;
  // A guardian's branch starts on its right-hand side.
  if (tail_protocol(m, -mark1::kPi / 2, true)) {
    g_tail = false;
    m.tail = false;
    m.req_res = false;
    m.id = dev.robot_id;
    out_dir.reset();
  }
  return m.req_res;
}

void Mark1Controller::State::echo_inhibition(Message& m) {
  if (now >= echo_until) return;
  m.inh = true;
  m.id = static_cast<std::uint8_t>(echo_id);
  if (out_dir) {
    out_dir->inh = true;
    out_dir->id = m.id;
  }
}

void Mark1Controller::State::guardian_step() {
  stop();
  // G_NTF: a runner that performed our task reports its feedback.
  for (const auto& h : per.heard) {
    // Addressed by the task colour (the RAB range cannot tell our runners
    // from another guardian's).
    if (h.from != Sender::runner || h.msg.req_res || h.msg.tail || h.msg.inh) continue;
    if (h.msg.colour != colour || !first_report(h.msg.id)) continue;
    if (conf) continue;
    if (h.msg.dir_feed) {
      conf = true;
      cnd = std::max(0, h.msg.cnd_cnt - 1);
    } else {
      cnd = std::min(mark1::kMaxCnd, h.msg.cnd_cnt + 1);
    }
  }
  prune_reports();
  hear_inhibition_requests();

  // A tail asks us to close its branch.
  if (!in_chain) {
    for (const auto& h : per.heard) {
      if (h.from != Sender::tail || !h.msg.req_res || h.msg.id != dev.robot_id) continue;
      in_chain = true;
      g_est = true;
      brn = static_cast<std::uint8_t>(std::min<int>(h.msg.brn + 1, mark1::kMaxBrn));
      if (brn >= p.tasks - 1) {
        complete = true;
      } else {
        g_tail = true;
        last_join_t = now;
        tres_id = -1;
      }
      break;
    }
  }

  Message m;
  m.id = dev.robot_id;
  m.gua = true;
  m.cnd_cnt = static_cast<std::uint8_t>(std::clamp(cnd, 0, mark1::kMaxCnd));
  m.conf = conf;
  m.colour = colour;
  m.chain = in_chain;
  m.est = g_est;
  m.brn = brn;
  m.tail = g_tail;
  if (!guardian_tail_step(m)) echo_inhibition(m);
  out_all = m;
}

// ---------------------------------------------------------------- link

// A chain member's own neighbour `h` that the RAB hears while the camera has
// had no chain member in sight in its direction for `after_s` (0 = off): a
// gap wider than the camera's 33.5 cm. A unit vector along the RAB bearing
// (its range is too noisy to use); zero otherwise. The clock runs from the
// last step the camera had it in sight, so that a neighbour heard only now
// and then (the RAB board keeps 10 messages a step, and a crowd of runners
// fills them) still counts.
//  - p.link_reach_unseen_s, an established link, either neighbour: the gap
//    closing of Fig 3.7 cannot see such a gap, and runners turn back there.
//  - p.link_keep_predecessor_s, a link or tail of a branch under
//    construction, its predecessor only, followed before anything else: the
//    branch has torn (a sweep dragging a bent branch, runners pushing).
//    Without it the torn-off end, which sees only its own side, drifts off
//    with the tail and may still close on the next guardian: a chain
//    reported complete that runners cannot follow.
V2 Mark1Controller::State::toward_unseen(const Heard* h, double& unseen_since, double after_s) const {
  if (after_s <= 0 || in_sight(h)) {
    unseen_since = -1;
    return {};
  }
  if (unseen_since < 0) unseen_since = now;
  if (!h || now - unseen_since < after_s) return {};
  return V2::polar(1.0, h->bearing_rad);
}

// Whether the camera sees a chain member where the RAB places `h`: matched
// with it, or any chain colour within the matching window of its bearing. In
// a straight branch the members behind one another share a bearing, and the
// one-to-one matching may give this one's blob to another's message, and a
// link would walk into a neighbour that is right there.
bool Mark1Controller::State::in_sight(const Heard* h) const {
  if (!h) return false;
  if (seen_of(h)) return true;
  for (const auto& r : per.robots)
    if (per.is_chain_colour(r.colour) && std::abs(mark1::wrap_pi(r.angle_rad - h->bearing_rad)) <= mark1::kMatchRad)
      return true;
  return false;
}

const mark1::Seen* Mark1Controller::State::seen_of(const Heard* h) const {
  if (!h) return nullptr;
  for (const auto& r : per.robots)
    if (r.heard >= 0 && &per.heard[static_cast<std::size_t>(r.heard)] == h) return &r;
  return nullptr;
}

void Mark1Controller::State::link_step() {
  stop();
  if (mk2) update_relay();
  if (!est) {
    for (const auto& h : per.heard) {
      const bool same_branch_link = (h.from == Sender::link || h.from == Sender::tail) && h.msg.brn == brn;
      // Mark II: the last link establishes itself when it closes the branch.
      const bool closer = !mk2 && h.from == Sender::guardian && h.msg.est && h.msg.brn == brn + 1;
      if ((same_branch_link || closer) && h.msg.est) est = true;
    }
  }
  out_all = chain_message();
  // Established: frozen in place (thesis), except that a gap wider than the
  // tolerance is still closed when p.link_close_gaps_when_established.
  if (est && !p.link_close_gaps_when_established) return;

  // Geometry from the camera: the two nearest chain members (Fig 3.7).
  const mark1::Seen* a = nullptr;
  const mark1::Seen* b = nullptr;
  for (const auto& r : per.robots) {
    if (!per.is_chain_colour(r.colour)) continue;
    if (!a) a = &r;
    else if (!b) {
      b = &r;
      break;
    }
  }
  // Better still: its own two neighbours, identified by BRN and LNK_NO over
  // the RAB and located by the camera, when both are matched this step.
  V2 reach;  // towards own neighbours heard but out of the camera's sight
  {
    const Heard* hp = predecessor();
    const Heard* hs = successor();
    const mark1::Seen* sp = seen_of(hp);
    const mark1::Seen* ss = seen_of(hs);
    if (est) {
      reach = reach + toward_unseen(hp, pred_unseen_since, p.link_reach_unseen_s);
      reach = reach + toward_unseen(hs, succ_unseen_since, p.link_reach_unseen_s);
    } else if (const V2 back = toward_unseen(hp, pred_lost_since, p.link_keep_predecessor_s); back.norm() > 1e-9) {
      move_vector(back + tam_clearance(), p.link_speed_cm_s);
      return;
    }
    if (sp && ss) {
      a = sp;
      b = ss;
    } else if (est && p.link_gaps_own_neighbours_only) {
      // An established link closes gaps only towards its own neighbours:
      // where branches cross, the nearest chain members may be another
      // branch's, and pulling towards them collapses the chain into a knot.
      a = sp ? sp : ss;
      b = nullptr;
    }
  }
  V2 v = reach;
  if (!a) {
    if (v.norm() > 1e-9) move_vector(v + tam_clearance(), p.link_speed_cm_s);
    return;
  }
  const double target = p.link_spacing_cm, tol = p.link_spacing_tolerance_cm;
  // Distance adjustment (Fig 3.7): along the neighbour farthest from the
  // target spacing, towards it if too far, away if too close. Our addition:
  // when both neighbours are outside the tolerance on the same side (the
  // chain is compressed or stretched here), both pulls are added, so that a
  // compressed stretch of chain relaxes instead of shuttling between its two
  // neighbours.
  const auto pull = [&](const mark1::Seen* n, double band) {
    const double e = n->distance_cm - target;
    if (std::abs(e) <= band || (est && e < 0)) return V2{};
    return n->pos * ((e > 0 ? 1.0 : -1.0) / std::max(n->distance_cm, 1.0));
  };
  const mark1::Seen* far = a;
  if (b && std::abs(b->distance_cm - target) > std::abs(a->distance_cm - target)) far = b;
  const mark1::Seen* other = b ? (far == a ? b : a) : nullptr;
  const double e_far = far->distance_cm - target;
  const double e_other = other ? other->distance_cm - target : 0.0;
  const bool same_side = other && (e_far > 0) == (e_other > 0);
  // With p.link_spacing_stop_cm below the tolerance, a link of a branch under
  // construction that finds a neighbour too close goes on correcting until
  // the neighbour farthest from the target is that close to it, or until it
  // stands halfway between two neighbours that are both too close (or both
  // too far): only they can make room. Without it alignment moves, which
  // straighten a bend and so shorten the gaps, leave every gap at the bottom
  // of the tolerance, 10 cm, and a branch takes half as many robots again.
  double band = tol;
  if (!est && p.link_spacing_stop_cm < tol) {
    if (e_far < -tol) spacing = true;  // compressed; a stretched gap (the tolerance's far edge) is left to the thesis's rule
    if (std::abs(e_far) <= p.link_spacing_stop_cm || (same_side && std::abs(e_far - e_other) < kBalancedCm))
      spacing = false;
    if (spacing) band = p.link_spacing_stop_cm;
  }
  v = v + pull(far, band);
  if (other && std::abs(e_other) > tol && same_side) v = v + pull(other, tol);
  // Alignment: towards the circular mean of the two bearings.
  if (b && !est) {
    const double dev_from_straight = mark1::kPi - std::abs(mark1::wrap_pi(a->angle_rad - b->angle_rad));
    // Beyond the tolerance the link aligns; with link_alignment_stop_deg it
    // goes on until it is that straight (hysteresis), so that a bend made by
    // the sweeping tail travels down the branch instead of settling as an arc.
    if (dev_from_straight > p.link_alignment_tolerance_deg * kDegToRad) aligning = true;
    if (dev_from_straight <= std::min(p.link_alignment_stop_deg, p.link_alignment_tolerance_deg) * kDegToRad)
      aligning = false;
    if (aligning) {
      const double sx = std::cos(a->angle_rad) + std::cos(b->angle_rad);
      const double sy = std::sin(a->angle_rad) + std::sin(b->angle_rad);
      if (std::abs(sx) > 1e-9 || std::abs(sy) > 1e-9) v = v + V2::polar(1.0, std::atan2(sy, sx));
    }
  }
  v = v + tam_clearance();
  if (v.norm() > 1e-9) move_vector(v, p.link_speed_cm_s);
}

// ---------------------------------------------------------------- tail

void Mark1Controller::State::tail_step() {
  stop();
  if (mk2) {
    update_relay();
    check_contacts();
  }
  Message m = chain_message();

  // A guardian not yet in the chain (Mark II: that no branch has reached yet,
  // other than our own branch's origin): close the branch on it.
  if (!closing) {
    for (const auto& h : per.heard)
      if (unreached_guardian(h) && h.seen && h.range_cm < p.guardian_detect_cm) {
        closing = true;
        closing_guardian = h.msg.id;
        mode_since = now;
        tres_id = -1;
        break;
      }
  }
  if (closing) {
    for (const auto& h : per.heard) {
      // Mark I: the guardian's BRN tells it took our branch. Mark II: its
      // acknowledgement, a T_RES addressed to us; a guardian established
      // without it took another branch's tail: give up closing on it.
      const bool taken = mk2 ? (h.msg.req_res && h.msg.id == dev.robot_id)
                             : (h.msg.id == closing_guardian && h.msg.est && h.msg.brn == brn + 1);
      if (mk2 && h.msg.id == closing_guardian && h.msg.est && !h.msg.req_res && now - mode_since > 3.0) {
        closing = false;
        break;
      }
      if (h.from == Sender::guardian && taken) {
        role = Role::link;
        est = true;
        closing = false;
        closed_on = closing_guardian;
        out_all = chain_message();
        return;
      }
    }
    if (closing && now - mode_since > kCloseTimeoutS) {
      closing = false;
    } else if (closing) {
      // Close up to the guardian first, so that the branch has no gap there.
      for (const auto& h : per.heard)
        if (h.from == Sender::guardian && h.msg.id == closing_guardian && h.seen &&
            h.range_cm > p.link_spacing_cm + 2.0) {
          move_vector(h.pos, p.link_speed_cm_s);
          mode_since = std::max(mode_since, now - kCloseTimeoutS + 3.0);  // keep trying while it closes
        }
      m.req_res = true;  // handover request: T_RES addressed to the guardian
      m.id = static_cast<std::uint8_t>(closing_guardian);
      if (mk2) {
        // Mark II: who asks, for the acknowledgement, in a ring state that
        // means "nothing" (ELECT, M4PI 1): the guardian reads its new
        // predecessor from this very message, and the tail's own ID must
        // never pass for an election candidate.
        m.elect = true;
        m.m4pi = 1;
        m.solved = false;
        m.source_id = dev.robot_id;
      }
      out_all = m;
      return;
    }
  }

  // The old tail also steps down when it sees the new one (T protocol rule).
  if (find_member(brn, mark1::next_link_no(link_no))) {
    role = Role::link;
    tres_id = -1;
    out_all = chain_message();
    return;
  }

  // The predecessor: the nearest chain member the camera sees.
  const mark1::Seen* pred = nullptr;
  for (const auto& r : per.robots)
    if (per.is_chain_colour(r.colour)) {
      pred = &r;
      break;
    }
  double dir = last_dir;  // without a predecessor: where it was
  bool in_place = true;
  V2 v;
  // Its own predecessor lost from sight (p.link_keep_predecessor_s): back to
  // it, no offers and no search until the branch is whole again.
  V2 back;
  if (p.link_keep_predecessor_s > 0) {
    back = toward_unseen(predecessor(), pred_lost_since, p.link_keep_predecessor_s);
  }
  const bool lost = back.norm() > 1e-9;
  if (lost) {
    in_place = false;
    v = back;
  } else if (pred) {
    dir = mark1::wrap_pi(pred->angle_rad + mark1::kPi);
    last_dir = dir;
    const double err = pred->distance_cm - p.link_spacing_cm;
    if (std::abs(err) > p.tail_spacing_tolerance_cm) {
      in_place = false;
      v = pred->pos * ((err > 0 ? 1.0 : -1.0) / std::max(pred->distance_cm, 1.0));
    }
  }
  const bool moving = tail_motion(lost ? nullptr : pred, in_place, v);
  if (tail_protocol(m, dir, in_place && !moving)) {
    role = Role::link;
    tres_id = -1;
    out_all = chain_message();
    out_dir.reset();
    return;
  }
  const V2 away = tam_clearance();
  if (away.norm() > 0) v = away;
  if (away.norm() > 0 && probing) tail_probe_blocked();  // the booth's clearance counts as blocked
  if (v.norm() > 1e-9) move_vector(v, moving ? tail_sweep_speed() : p.link_speed_cm_s);
  if (tres_id >= 0) stop();
  out_all = m;
}

}  // namespace tsswarm::controller
