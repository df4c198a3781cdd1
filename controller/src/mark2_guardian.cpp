// Mark II (thesis §4.1): the guardian's side of the closed-loop chain — every
// guardian starts its own branch at once; the loop is a message bus on which
// the guardians elect a leader (Chang–Roberts), label themselves and run the
// depth-first search of the permutation tree (mark2_search.hpp). Links and
// tails relay the ring state (update_relay). docs/controller-mark2.md.
//
// The ring runs the way the branches grow: guardian -> its links 1, 2, ...
// -> the guardian its branch closed on -> that guardian's branch -> ... Each
// member keeps sending the last ring state it heard from its predecessor, so
// nothing depends on one packet; every ring state is idempotent (a maximum,
// a label, an M4PI one step ahead), so hearing it twice changes nothing.
//
// Ring states (ELECT, M4PI, SOURCE_ID):
//   1, 0, id     election: the largest ID seen so far
//   1, 1, -      nothing heard yet (links only); a closing tail's handover
//                request also says this, with its own ID as SOURCE_ID
//   1, 3, label  labelling: the sender's label
//   0, k, id     search: M4PI k of the sender's candidate (+ SOLVED)
#include <algorithm>

#include "mark1_state.hpp"

namespace tsswarm::controller {

namespace {
constexpr std::uint8_t kElectCandidate = 0;
constexpr std::uint8_t kElectNothing = 1;
constexpr std::uint8_t kElectLabel = 3;
constexpr double kAckS = 3.0;         // a guardian acknowledges the tail it accepted this long
}  // namespace

void Mark1Controller::State::update_relay() {
  const Heard* pr = predecessor();
  if (!pr) return;
  const Message& h = pr->msg;
  if (h.elect && h.m4pi == kElectNothing) return;
  relay.valid = true;
  relay.elect = h.elect;
  relay.m4pi = h.m4pi;
  relay.solved = h.solved;
  relay.source_id = h.source_id;
}

// A tail that comes this close to a member of another branch (not the
// guardian it is closing on) reports a contact: branches built in parallel
// can meet and merge (§4.2.2).
void Mark1Controller::State::check_contacts() {
  bool now_in = false;
  for (const auto& h : per.heard)
    if ((h.from == Sender::link || h.from == Sender::tail) && h.msg.brn != brn && h.seen &&
        h.range_cm < p.branch_contact_cm)
      now_in = true;
  if (now_in && !in_contact) ++contacts;
  in_contact = now_in;
}

Message Mark1Controller::State::guardian_ring_message() const {
  Message m;
  m.id = dev.robot_id;
  m.gua = true;
  m.colour = colour;
  m.est = g_est;
  m.brn = brn;
  m.tail = g_tail;
  switch (phase) {
    case Mark2Phase::election:
      m.elect = true;
      m.m4pi = kElectCandidate;
      m.source_id = elect_max;
      break;
    case Mark2Phase::labelling:
      m.elect = true;
      m.m4pi = kElectLabel;
      m.source_id = static_cast<std::uint8_t>(label);
      break;
    case Mark2Phase::search:
      m.m4pi = static_cast<std::uint8_t>(search->m4pi());
      m.solved = search->solved();
      m.cnd_cnt = static_cast<std::uint8_t>(search->cnd());
      m.source_id = dev.robot_id;
      break;
  }
  return m;
}

void Mark1Controller::State::guardian_step_mark2() {
  stop();
  // SEQ_NTF: a runner that completed a sequence at our task reports the
  // verdict on the candidate it tested (addressed by our task's colour).
  for (const auto& h : per.heard) {
    if (h.from != Sender::runner || !h.msg.seq_ntf || h.msg.colour != colour) continue;
    if (!first_report(h.msg.id)) continue;
    if (phase == Mark2Phase::search) search->on_report(h.msg.m4pi, h.msg.dir_feed);
  }
  prune_reports();
  hear_inhibition_requests();  // as in Mark I

  // Another guardian's branch reaches us: its tail hands over. Its last
  // member is our ring predecessor from now on.
  if (!g_est) {
    for (const auto& h : per.heard) {
      if (h.from != Sender::tail || !h.msg.req_res || h.msg.id != dev.robot_id || h.msg.brn == brn) continue;
      g_est = true;
      in_tag = h.msg.brn;
      in_link_no = h.msg.link_no;
      // Acknowledge that tail (its request carries its own ID as
      // SOURCE_ID): a tail of another branch that asked at the same time
      // hears no acknowledgement and does not take us for its end.
      ack_id = h.msg.source_id;
      ack_until = now + kAckS;
      break;
    }
  }

  // The ring: what our predecessor relays.
  if (g_est) {
    if (const Heard* pr = find_member(static_cast<std::uint8_t>(in_tag), in_link_no)) {
      const Message& r = pr->msg;
      switch (phase) {
        case Mark2Phase::election:
          if (r.elect && r.m4pi == kElectCandidate) {
            if (r.source_id == dev.robot_id) {  // our ID went round: elected
              leader = true;
              label = p.tasks - 1;
              phase = Mark2Phase::labelling;
            } else {
              elect_max = std::max(elect_max, r.source_id);
            }
          } else if (r.elect && r.m4pi == kElectLabel && r.source_id > 0 && !leader) {
            label = r.source_id - 1;
            phase = Mark2Phase::labelling;
          }
          break;
        case Mark2Phase::labelling:
          if (leader && r.elect && r.m4pi == kElectLabel && r.source_id == 0) {
            // Label a came back round: every guardian has its label.
            search.emplace(p.tasks, label);
            phase = Mark2Phase::search;
          } else if (!leader && !r.elect) {  // the leader has started the search
            search.emplace(p.tasks, label);
            phase = Mark2Phase::search;
            search->on_ring(r.m4pi, r.solved);
          }
          break;
        case Mark2Phase::search:
          if (!r.elect) search->on_ring(r.m4pi, r.solved);
          break;
      }
    }
  }
  complete = phase != Mark2Phase::election;

  Message m = guardian_ring_message();
  bool addressed = guardian_tail_step(m);  // our own branch, as Mark I's
  if (!addressed && now < ack_until) {  // T_RES to the tail whose branch we accepted
    m.req_res = true;
    m.id = static_cast<std::uint8_t>(ack_id);
    addressed = true;
    out_dir.reset();
  }
  if (!addressed) echo_inhibition(m);
  out_all = m;
}

}  // namespace tsswarm::controller
