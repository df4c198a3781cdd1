// Coordinator::open: a new notebook gets its header; a notebook with a run in
// progress is replayed into a fresh experiment and the run resumed.
#include <cmath>
#include <map>

#include "tsswarm/coordinator/coordinator.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace tsswarm::coordinator {
namespace {

std::uint64_t parse_address(const std::string& hex) { return std::stoull(hex, nullptr, 16); }

// "experiment.seed is 1 in the notebook, 2 here" for the first key that differs.
std::string first_difference(const nlohmann::json& was, const nlohmann::json& now) {
  for (const auto& [k, v] : now.items()) {
    if (!was.contains(k)) return "experiment." + k + " is missing in the notebook";
    if (was[k] != v) return "experiment." + k + " is " + was[k].dump() + " in the notebook, " + v.dump() + " here";
  }
  for (const auto& [k, v] : was.items())
    if (!now.contains(k)) return "the notebook has experiment." + k + " = " + v.dump() + ", this configuration has none";
  return "";
}

}  // namespace

bool Coordinator::open(const std::vector<nlohmann::json>& previous, double now_s, double wall_s) {
  now_ = now_s;
  wall_ = wall_s;
  opened_s_ = now_s;
  next_nd_s_ = now_s;
  const std::string where = nb_.path().string();
  if (previous.empty()) {
    nb_.append({{"kind", "header"},
                {"format", kNotebookFormat},
                {"format_version", kNotebookVersion},
                {"tsswarm_version", TSSWARM_VERSION},
                {"wall_s", wall_s},
                {"identity", identity_json(cfg_)},
                {"config", config_json(cfg_)}});
    log("coordinator_started", {{"port", cfg_.port}, {"baud", cfg_.baud}});
    query_xbee();
    return false;
  }
  const auto& h = previous.front();
  if (!h.is_object() || h.value("kind", "") != "header" || h.value("format", "") != kNotebookFormat)
    throw RecoveryError(where + ": not a coordinator notebook (its first line is no notebook header)");
  if (h.value("format_version", 0) != kNotebookVersion)
    throw RecoveryError(where + ": notebook format version " + h.value("format_version", nlohmann::json(0)).dump() +
                        ", this coordinator writes " + std::to_string(kNotebookVersion));
  if (const auto d = first_difference(h.value("identity", nlohmann::json::object()), identity_json(cfg_)); !d.empty())
    throw RecoveryError(where + " belongs to another experiment: " + d +
                        "; give another notebook.path (or the configuration that wrote it)");

  // What the notebook says.
  std::map<long long, std::vector<Event>> events;
  long long last_step = -1;
  double last_step_wall = wall_s;
  bool started = false;
  std::size_t replayed_events = 0;
  for (std::size_t i = 1; i < previous.size(); ++i) {
    const auto& l = previous[i];
    const std::string ev = l.value("event", "");
    if (ev == "experiment_finished")
      throw RecoveryError(where + ": holds a finished run (" + l.value("status", std::string("?")) +
                          "); give another notebook.path for a new run");
    if (ev == "tam_discovered" || ev == "tam_address_changed") {
      const int k = l.value("tam", -1);
      if (k >= 0 && k < cfg_.m) registry_.at(k).address = parse_address(l.value("address", std::string("0")));
      continue;
    }
    if (ev == "experiment_started") {
      started = true;
      started_wall_s_ = l.value("wall_s", wall_s);
    }
    if (!started) continue;
    // The last step done and the wall time it was seen at: "step" lines, and
    // state reports ("next_step" = the step about to run).
    long long s = -1;
    if (l.contains("step") && l["step"].is_number_integer()) s = l["step"].get<long long>();
    if (l.contains("next_step") && l["next_step"].is_number_integer()) s = l["next_step"].get<long long>() - 1;
    if (s >= 0 && s >= last_step) {
      last_step = s;
      last_step_wall = l.value("wall_s", last_step_wall);
    }
    Event e{Event::byte, l.value("tam", -1), 0, 0};
    if (ev == "robot_entered")
      e.kind = Event::entered;
    else if (ev == "robot_left")
      e.kind = Event::left;
    else if (ev == "robot_byte") {
      e.value = static_cast<std::uint8_t>(l.value("byte", 0));
      e.count = static_cast<std::uint8_t>(l.value("count", 0));
    } else
      continue;
    if (e.tam < 0 || e.tam >= cfg_.m || !l.contains("step"))
      throw RecoveryError(where + ":" + std::to_string(i + 1) + ": a robot event without a valid tam and step");
    events[l["step"].get<long long>()].push_back(e);
    ++replayed_events;
  }
  if (!started) {
    // Stopped before the experiment began: nothing to replay; discovery goes on.
    log("coordinator_started", {{"port", cfg_.port}, {"baud", cfg_.baud}, {"notebook_reopened", true}});
    query_xbee();
    return false;
  }

  // Replay: the same inputs at the same steps give the same experiment.
  replaying_ = true;
  exp_->init(cfg_.seed, cfg_.m);
  phase_ = Phase::running;
  for (step_ = 0; step_ <= last_step;) {
    if (const auto it = events.find(step_); it != events.end()) pending_ = it->second;
    do_step();
  }
  // The time the coordinator was away passed for the robots too: the
  // experiment clock jumps over it (steps without events).
  const double gap_s = std::max(0.0, wall_s - last_step_wall);
  const long long gap_steps = static_cast<long long>(std::floor(gap_s / cfg_.step_period_s));
  for (long long i = 0; i < gap_steps && !exp_->finished(); ++i) do_step();
  replaying_ = false;
  status_ = "running";
  step0_ = step_;
  clock0_s_ = now_s;
  for (auto& t : registry_.all()) {
    t.leds_dirty = t.byte_dirty = true;  // the TAMs get their commanded state again
    t.online = false;
    t.heard_ever = true;  // a report makes it "back"
    t.last_heard_s = now_s;
  }
  nb_.append({{"kind", "event"},
              {"event", "coordinator_resumed"},
              {"clock_s", 0.0},
              {"wall_s", wall_s},
              {"step", step_ - 1},
              {"t_s", static_cast<double>(step_ - 1) * cfg_.step_period_s},
              {"gap_s", gap_s},
              {"replayed_events", replayed_events},
              {"sequences", exp_->record().sequences()}});
  say("resumed the run of " + where + " at t = " + std::to_string(static_cast<double>(step_) * cfg_.step_period_s) +
      " s (" + std::to_string(replayed_events) + " events replayed, " + std::to_string(exp_->record().sequences()) +
      " correct sequences so far, " + std::to_string(gap_s) + " s away)");
  query_xbee();
  if (exp_->finished()) finish("finished");
  return true;
}

}  // namespace tsswarm::coordinator
