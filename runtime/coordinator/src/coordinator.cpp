#include "tsswarm/coordinator/coordinator.hpp"

#include <cmath>
#include <cstdio>

#include "tsswarm/coordinator/results.hpp"
#include "tsswarm/protocol/tam_coord.h"
#include "tsswarm/protocol/tam_robot.h"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace tsswarm::coordinator {

class Coordinator::Port final : public experiment::TamPort {
 public:
  explicit Port(Coordinator& c) : c_(c) {}
  void set_colour(int tam, hal::Colour col) override { c_.command_colour(tam, col); }
  void set_robot_byte(int tam, std::optional<std::uint8_t> b) override { c_.command_byte(tam, b); }

 private:
  Coordinator& c_;
};

namespace {

XbeeOptions xbee_options(const Config& c) {
  XbeeOptions o;
  o.at_timeout_s = c.at_timeout_s;
  o.at_retries = c.at_retries;
  o.transmit_timeout_s = c.transmit_timeout_s;
  o.transmit_retries = c.transmit_retries;
  o.nd_window_s = c.nd_window_s;
  return o;
}

std::string hex_bytes(std::span<const std::uint8_t> b) {
  std::string s;
  char buf[4];
  for (const auto x : b) {
    std::snprintf(buf, sizeof buf, "%02x", x);
    s += buf;
  }
  return s;
}

const char* verdict_name(std::optional<std::uint8_t> b) {
  if (!b) return "none";
  switch (*b) {
    case TAM_ROBOT_RIGHT: return "right";
    case TAM_ROBOT_WRONG: return "wrong";
    case TAM_ROBOT_DONE: return "done";
    default: return "other";
  }
}

}  // namespace

Coordinator::Coordinator(const Config& c, ByteStream& link, Notebook& notebook, std::ostream* progress)
    : cfg_(c),
      nb_(notebook),
      progress_(progress),
      client_(link, xbee_options(c)),
      registry_(c.tams),
      port_(std::make_unique<Port>(*this)) {
  experiment::SequencingParams params;
  params.task_duration_s = c.task_duration_s;
  params.target_sequences = c.target_sequences;
  // Mark I: feedback after every task; Mark II: only after a whole sequence
  // (the booths wait for the robot's count byte, docs/protocols/tam-robot.md).
  if (c.type == "mark2")
    exp_ = std::make_unique<experiment::Mark2Experiment>(*port_, params);
  else
    exp_ = std::make_unique<experiment::Mark1Experiment>(*port_, params);
  steps_per_alive_ = std::max(1LL, std::llround(1.0 / c.step_period_s));
  booth_completed_.assign(static_cast<std::size_t>(c.m), 0);
  client_.on_node = [this](const xbee::NodeInfo& n) { on_node(n); };
  client_.on_receive = [this](const xbee::ReceivePacket& p) { on_receive(p); };
  client_.on_modem_status = [this](std::uint8_t s) {
    log("modem_status", {{"status", s}});
    say("XBee modem status 0x" + hex_bytes(std::span<const std::uint8_t>(&s, 1)));
  };
}

Coordinator::~Coordinator() = default;

double Coordinator::experiment_time_s() const { return static_cast<double>(step_) * cfg_.step_period_s; }

void Coordinator::log(const std::string& event, nlohmann::json fields) {
  if (replaying_) return;
  nlohmann::json line = {{"kind", "event"}, {"event", event}, {"clock_s", now_ - opened_s_}, {"wall_s", wall_}};
  for (auto& [k, v] : fields.items()) line[k] = v;
  nb_.append(line);
}

void Coordinator::say(const std::string& line) {
  if (replaying_ || !progress_) return;
  char buf[32];
  if (phase_ == Phase::running || phase_ == Phase::finished)
    std::snprintf(buf, sizeof buf, "[t = %8.2f s] ", experiment_time_s());
  else
    std::snprintf(buf, sizeof buf, "[%8.2f s] ", now_ - opened_s_);
  *progress_ << buf << line << "\n" << std::flush;
}

void Coordinator::query_xbee() {
  // Our own XBee: API mode (must be 2), node identifier (the TAMs look for
  // COORD), 64-bit address. Nothing is changed on it.
  client_.at("AP", {}, [this](const std::optional<xbee::AtResponse>& r) {
    if (!r) {
      xbee_error_ = client_.counters().at_responses == 0
                        ? "the XBee does not answer AT commands (is it in API mode 2 at " +
                              std::to_string(cfg_.baud) + " baud? see docs/coordinator.md)"
                        : "the XBee does not answer the AP command";
      log("xbee_not_answering", {{"command", "AP"}});
      return;
    }
    if (r->status == 0 && r->value.size() == 1 && r->value[0] != 2) {
      xbee_error_ = "the XBee is in API mode " + std::to_string(r->value[0]) + ", not 2 (set AP=2)";
    }
    log("xbee_api_mode", {{"value", r->value.empty() ? -1 : r->value[0]}, {"status", r->status}});
  });
  client_.at("NI", {}, [this](const std::optional<xbee::AtResponse>& r) {
    if (!r || r->status != 0) return;
    const std::string ni(r->value.begin(), r->value.end());
    log("xbee_node_identifier", {{"ni", ni}});
    if (ni != TAM_COORD_NODE_ID) say("warning: the XBee's node identifier is \"" + ni + "\"; the TAMs look for \"" TAM_COORD_NODE_ID "\" (set NI)");
  });
  auto sh = std::make_shared<std::uint64_t>(0);
  client_.at("SH", {}, [sh](const std::optional<xbee::AtResponse>& r) {
    if (r && r->status == 0)
      for (const auto b : r->value) *sh = (*sh << 8) | b;
  });
  client_.at("SL", {}, [this, sh](const std::optional<xbee::AtResponse>& r) {
    if (!r || r->status != 0) return;
    std::uint64_t lo = 0;
    for (const auto b : r->value) lo = (lo << 8) | b;
    log("xbee_address", {{"address", xbee::address_hex((*sh << 32) | lo)}});
  });
}

void Coordinator::tick(double now_s, double wall_s) {
  now_ = now_s;
  wall_ = wall_s;
  client_.poll(now_);
  if (phase_ == Phase::finished) {
    drain();
    return;
  }
  if (now_ >= next_nd_s_ && !client_.discovering()) {
    client_.discover();
    next_nd_s_ = now_ + cfg_.nd_window_s + (registry_.all_discovered() ? cfg_.discovery_period_s : 1.0);
  }
  if (phase_ == Phase::waiting_for_tams && registry_.all_reported()) start();
  if (phase_ == Phase::running) run_steps();
  if (phase_ == Phase::finished) return;
  check_vanished();
  poll_greetings();
  flush_commands();
}

void Coordinator::poll_greetings() {
  if (phase_ != Phase::running || cfg_.greeting_poll_s <= 0) return;
  for (auto& t : registry_.all()) {
    if (!t.address || !t.online || !t.present_told || t.robot_byte != TAM_ROBOT_HELLO) continue;
    if (t.leds_dirty || t.in_flight || now_ < t.next_poll_s) continue;
    t.leds_dirty = true;  // SET_LEDS (unchanged colour): the TAM answers with its state
    t.next_poll_s = now_ + cfg_.greeting_poll_s;
  }
}

double Coordinator::next_due_s() const {
  const double poll_s = now_ + 0.005;  // look at the link at least every 5 ms
  if (phase_ != Phase::running) return poll_s;
  const double step_due = clock0_s_ + static_cast<double>(step_ - step0_) * cfg_.step_period_s;
  return std::min(step_due, poll_s);
}

void Coordinator::on_node(const xbee::NodeInfo& n) {
  const int k = registry_.by_ni(n.ni);
  if (k < 0) {
    if (n.ni != TAM_COORD_NODE_ID && unknown_nodes_.insert(n.ni).second) {
      log("unknown_node", {{"ni", n.ni}, {"address", xbee::address_hex(n.address)}});
      say("node \"" + n.ni + "\" (" + xbee::address_hex(n.address) + ") is not a TAM of this experiment; ignored");
    }
    return;
  }
  TamRecord& t = registry_.at(k);
  if (!t.address) {
    t.address = n.address;
    log("tam_discovered", {{"tam", k}, {"ni", n.ni}, {"address", xbee::address_hex(n.address)}});
    say("TAM " + std::to_string(k) + " \"" + n.ni + "\" discovered at " + xbee::address_hex(n.address));
    t.leds_dirty = t.byte_dirty = true;  // SET_LEDS makes it report its state
    t.last_heard_s = now_;
  } else if (*t.address != n.address) {
    log("tam_address_changed",
        {{"tam", k}, {"ni", n.ni}, {"address", xbee::address_hex(n.address)}, {"was", xbee::address_hex(*t.address)}});
    say("TAM " + std::to_string(k) + " \"" + n.ni + "\" now answers at " + xbee::address_hex(n.address));
    t.address = n.address;
    t.leds_dirty = t.byte_dirty = true;
  } else if (!t.online) {
    t.leds_dirty = true;  // it is on the air: ask for its state
  }
}

void Coordinator::on_receive(const xbee::ReceivePacket& p) {
  const int k = registry_.by_address(p.source);
  if (k < 0) {
    ++counters_.unknown_sources;
    // Perhaps a TAM of ours that booted after the last discovery: look again
    // now (or as soon as the discovery in progress ends).
    if (!registry_.all_discovered()) next_nd_s_ = now_;
    if (unknown_sources_.insert(p.source).second)
      log("unknown_source", {{"address", xbee::address_hex(p.source)}, {"data", hex_bytes(p.data)}});
    return;
  }
  if (const auto r = parse_state_report(p.data)) {
    handle_report(k, *r);
    return;
  }
  const std::string err = message_error(p.data);
  if (err.empty()) {
    ++counters_.other_messages;
    log("tam_message", {{"tam", k}, {"type", p.data[0]}, {"data", hex_bytes(p.data)}});
    return;
  }
  ++counters_.corrupt_messages;
  log("corrupt_message", {{"tam", k}, {"error", err}, {"data", hex_bytes(p.data)}});
}

void Coordinator::handle_report(int k, const TamStateReport& r) {
  TamRecord& t = registry_.at(k);
  ++counters_.reports;
  ++t.reports;
  const bool first = !t.last_report;
  const bool was_online = t.online;
  t.last_heard_s = now_;
  t.online = true;
  if (!was_online && t.heard_ever) {
    log("tam_back", {{"tam", k}});
    say("TAM " + std::to_string(k) + " \"" + t.ni + "\" is back");
    t.leds_dirty = t.byte_dirty = true;
  }
  t.heard_ever = true;
  const hal::Rgb8 want = hal::colour_rgb(t.colour);
  const bool rebooted = t.confirmed && (r.boot || (!r.extended && same_rgb(r.leds, {0, 0, 0}) && !same_rgb(want, {0, 0, 0})));
  if (rebooted) {
    ++t.reboots;
    ++counters_.reboots;
    t.confirmed = false;
    t.leds_dirty = t.byte_dirty = true;
    t.byte_count_seen.reset();
    t.last_byte_seen.reset();
    log("tam_rebooted", {{"tam", k}});
    say("TAM " + std::to_string(k) + " \"" + t.ni + "\" rebooted: its commanded state is sent again");
  } else if (!same_rgb(r.leds, want) && !t.leds_dirty && !t.in_flight && t.confirmed) {
    t.leds_dirty = true;  // it shows something else: tell it again
    log("tam_leds_mismatch", {{"tam", k}, {"reported", {r.leds.r, r.leds.g, r.leds.b}}});
  }
  nlohmann::json f = {{"tam", k},
                      {"leds", {r.leds.r, r.leds.g, r.leds.b}},
                      {"present", r.robot_present},
                      {"battery_mv", r.battery_mv},
                      {"robot_byte", r.last_byte},
                      {"count", r.byte_count},
                      {"boot", r.boot}};
  if (phase_ == Phase::running) {
    f["next_step"] = step_;
  }
  log("tam_state", f);
  if (r.battery_low && (first || !t.last_report->battery_low)) {
    log("tam_battery_low", {{"tam", k}, {"battery_mv", r.battery_mv}});
    say("TAM " + std::to_string(k) + " \"" + t.ni + "\": battery low (" + std::to_string(r.battery_mv) + " mV)");
  }
  t.last_report = r;

  // A new robot byte: the TAM's count moved (10-byte reports), or the byte
  // changed (original 8-byte reports, which have no count).
  bool new_byte = false;
  if (r.extended) {
    if (t.byte_count_seen && *t.byte_count_seen != r.byte_count) {
      new_byte = true;
      const int missed = (static_cast<int>(r.byte_count) - *t.byte_count_seen + 256) % 256 - 1;
      counters_.missed_bytes += static_cast<std::uint64_t>(missed);
    }
    t.byte_count_seen = r.byte_count;
  } else {
    if (t.last_byte_seen && *t.last_byte_seen != r.last_byte) new_byte = true;
  }
  t.last_byte_seen = r.last_byte;
  if (phase_ != Phase::running) return;
  if (r.robot_present != t.present_told) {
    pending_.push_back({r.robot_present ? Event::entered : Event::left, k, 0, 0});
    t.present_told = r.robot_present;
  }
  if (new_byte) pending_.push_back({Event::byte, k, r.last_byte, r.byte_count});
}

void Coordinator::start() {
  quiet_commands_ = true;
  exp_->init(cfg_.seed, cfg_.m);
  quiet_commands_ = false;
  phase_ = Phase::running;
  status_ = "running";
  step_ = step0_ = 0;
  clock0_s_ = now_;
  started_wall_s_ = wall_;
  nlohmann::json tams = nlohmann::json::array();
  for (const auto& t : registry_.all())
    tams.push_back({{"tam", t.index}, {"ni", t.ni}, {"address", xbee::address_hex(*t.address)},
                    {"colour", std::string(hal::colour_name(t.colour))}});
  nlohmann::json hidden = nlohmann::json::array();
  for (const auto c : exp_->record().hidden_colours) hidden.push_back(std::string(hal::colour_name(c)));
  log("experiment_started", {{"step", 0}, {"t_s", 0.0}, {"seed", cfg_.seed}, {"m", cfg_.m}, {"tams", tams},
                             {"hidden_sequence", hidden}});
  std::string seq;
  for (const auto& h : hidden) seq += (seq.empty() ? "" : " -> ") + h.get<std::string>();
  say("all " + std::to_string(cfg_.m) + " TAMs ready: experiment started (seed " + std::to_string(cfg_.seed) +
      ", hidden sequence " + seq + ")");
  for (auto& t : registry_.all()) {
    t.present_told = false;
    if (t.last_report && t.last_report->robot_present) {
      pending_.push_back({Event::entered, t.index, 0, 0});
      t.present_told = true;
    }
  }
}

void Coordinator::run_steps() {
  while (phase_ == Phase::running) {
    const double due = clock0_s_ + static_cast<double>(step_ - step0_) * cfg_.step_period_s;
    if (now_ + 1e-9 < due) break;
    do_step();
  }
}

void Coordinator::deliver(const Event& e) {
  const double t = experiment_time_s();
  TamRecord& r = registry_.at(e.tam);
  switch (e.kind) {
    case Event::left:
      r.present_told = false;
      log("robot_left", {{"step", step_}, {"t_s", t}, {"tam", e.tam}});
      say("robot left TAM " + std::to_string(e.tam));
      exp_->on_robot_left(e.tam, t);
      break;
    case Event::entered:
      r.present_told = true;
      log("robot_entered", {{"step", step_}, {"t_s", t}, {"tam", e.tam}});
      say("robot entered TAM " + std::to_string(e.tam));
      exp_->on_robot_entered(e.tam, t);
      break;
    case Event::byte:
      ++counters_.robot_bytes;
      r.byte_count_seen = e.count;
      r.last_byte_seen = e.value;
      log("robot_byte", {{"step", step_}, {"t_s", t}, {"tam", e.tam}, {"byte", e.value}, {"count", e.count}});
      exp_->on_byte(e.tam, e.value, t);
      break;
  }
}

void Coordinator::do_step() {
  const double t = experiment_time_s();
  std::vector<Event> events;
  events.swap(pending_);
  for (const auto& e : events) deliver(e);
  exp_->step(t);
  for (int k = 0; k < cfg_.m; ++k) {
    const auto& b = exp_->booth(k);
    int& seen = booth_completed_[static_cast<std::size_t>(k)];
    if (b.tasks_completed() != seen) {
      seen = b.tasks_completed();
      const char* v = verdict_name(b.byte_to_robot());
      log("task_completed", {{"step", step_}, {"t_s", t}, {"tam", k}, {"robot", b.robot_id() ? *b.robot_id() : -1},
                             {"verdict", v}});
      say("robot " + std::to_string(b.robot_id() ? *b.robot_id() : -1) + " completed the task at TAM " +
          std::to_string(k) + ": " + v);
    }
  }
  const auto& rec = exp_->record();
  while (sequences_seen_ < rec.sequences()) {
    const double ts = rec.sequence_times_s[static_cast<std::size_t>(sequences_seen_)];
    ++sequences_seen_;
    log("sequence_completed", {{"step", step_}, {"t_s", ts}, {"n", sequences_seen_}});
    say("correct sequence " + std::to_string(sequences_seen_) + " of " + std::to_string(cfg_.target_sequences));
  }
  if (step_ % steps_per_alive_ == 0) log("alive", {{"step", step_}, {"t_s", t}});
  ++step_;
  if (replaying_) return;
  if (exp_->finished())
    finish("finished");
  else if (cfg_.duration_s > 0 && t + 1e-9 >= cfg_.duration_s)
    finish("time cap");
}

void Coordinator::finish(const std::string& status) {
  phase_ = Phase::finished;
  status_ = status;
  const auto& rec = exp_->record();
  log("experiment_finished", {{"step", step_ - 1}, {"t_s", static_cast<double>(step_ - 1) * cfg_.step_period_s}, {"status", status},
                              {"sequences", rec.sequences()}, {"sequence_times_s", rec.sequence_times_s}});
  say("experiment " + status + ": " + std::to_string(rec.sequences()) + " correct sequences");
  finished_at_s_ = now_;
  write_results();
  if (!cfg_.batch_results.empty()) {
    const int run = append_batch_record(cfg_.batch_results, cfg_, results());
    say("run " + std::to_string(run) + " appended to " + cfg_.batch_results);
  }
  drain();
}

void Coordinator::drain() {
  // The last commands (the verdict of the final task) still go out; then,
  // if asked, the TAMs are switched off.
  if (drained_) return;
  flush_commands();
  bool busy = false;
  for (const auto& t : registry_.all())
    busy = busy || (t.address && t.online && (t.in_flight || t.leds_dirty || t.byte_dirty));
  const double limit = cfg_.transmit_timeout_s * (cfg_.transmit_retries + 1) + cfg_.resend_backoff_s + 1.0;
  if (busy && now_ - finished_at_s_ < limit) return;
  drained_ = true;
  if (cfg_.shutdown_tams_at_end) {
    for (const auto& t : registry_.all())
      if (t.address) client_.transmit(*t.address, shutdown_message());
    log("tams_shut_down");
  }
}

void Coordinator::stop(double now_s, double wall_s) {
  now_ = now_s;
  wall_ = wall_s;
  if (phase_ == Phase::finished) return;
  log("coordinator_stopped", {{"step", phase_ == Phase::running ? step_ - 1 : -1}});
  status_ = phase_ == Phase::running ? "interrupted" : "interrupted before the start";
  if (phase_ == Phase::running) write_results();
}

void Coordinator::check_vanished() {
  const double limit = cfg_.vanish_after_s();
  for (auto& t : registry_.all()) {
    if (!t.address) continue;
    if (t.online && now_ - t.last_heard_s > limit) {
      t.online = false;
      ++t.vanished;
      ++counters_.vanished;
      log("tam_vanished", {{"tam", t.index}, {"silent_s", now_ - t.last_heard_s}});
      say("TAM " + std::to_string(t.index) + " \"" + t.ni + "\" silent for " +
          std::to_string(static_cast<int>(now_ - t.last_heard_s)) + " s: missing; it is asked again");
      t.leds_dirty = true;
      t.last_heard_s = now_;  // ask again every `limit` seconds
    } else if (!t.online && t.heard_ever && now_ - t.last_heard_s > cfg_.report_period_s) {
      t.leds_dirty = true;  // a probe: SET_LEDS makes it answer
      t.last_heard_s = now_;
    }
  }
}

void Coordinator::flush_commands() {
  for (auto& t : registry_.all()) {
    if (!t.address || t.in_flight || now_ < t.next_try_s) continue;
    if (t.leds_dirty)
      send_command(t.index, true);
    else if (t.byte_dirty)
      send_command(t.index, false);
  }
}

void Coordinator::send_command(int k, bool leds) {
  TamRecord& t = registry_.at(k);
  std::vector<std::uint8_t> msg;
  if (leds) {
    msg = set_leds_message(hal::colour_rgb(t.colour));
    t.leds_dirty = false;
  } else {
    msg = write_robot_message(t.robot_byte);
    t.byte_dirty = false;
  }
  t.in_flight = true;
  client_.transmit(*t.address, msg, [this, k, leds](bool ok, std::uint8_t delivery) {
    TamRecord& r = registry_.at(k);
    r.in_flight = false;
    if (ok) {
      r.confirmed = true;
      r.failed_transmits = 0;
      return;
    }
    ++counters_.transmit_failures;
    ++r.failed_transmits;
    (leds ? r.leds_dirty : r.byte_dirty) = true;
    r.next_try_s = now_ + cfg_.resend_backoff_s;
    log("transmit_failed", {{"tam", k}, {"message", leds ? "SET_LEDS" : "WRITE_ROBOT"}, {"delivery_status", delivery}});
    if (r.failed_transmits == 1) say("TAM " + std::to_string(k) + " \"" + r.ni + "\": " + (leds ? "SET_LEDS" : "WRITE_ROBOT") + " not delivered; retrying");
  });
}

void Coordinator::command_colour(int tam, hal::Colour c) {
  TamRecord& t = registry_.at(tam);
  t.colour = c;
  t.leds_dirty = true;
  if (!quiet_commands_) log("set_colour", {{"step", step_}, {"tam", tam}, {"colour", std::string(hal::colour_name(c))}});
}

void Coordinator::command_byte(int tam, std::optional<std::uint8_t> b) {
  TamRecord& t = registry_.at(tam);
  t.robot_byte = b;
  t.byte_dirty = true;
  if (!quiet_commands_)
    log("set_robot_byte", {{"step", step_}, {"tam", tam}, {"byte", b ? nlohmann::json(*b) : nlohmann::json(nullptr)}});
}

nlohmann::json Coordinator::results() const {
  using nlohmann::json;
  json tams = json::array();
  for (const auto& t : registry_.all()) {
    json j = {{"tam", t.index},
              {"ni", t.ni},
              {"address", t.address ? json(xbee::address_hex(*t.address)) : json(nullptr)},
              {"colour", std::string(hal::colour_name(t.colour))},
              {"online", t.online},
              {"reports", t.reports},
              {"reboots", t.reboots},
              {"vanished", t.vanished},
              {"robot_present", t.last_report ? json(t.last_report->robot_present) : json(nullptr)},
              {"battery_mv", t.last_report ? json(t.last_report->battery_mv) : json(nullptr)}};
    tams.push_back(std::move(j));
  }
  const auto& lc = client_.counters();
  const double exp_t = phase_ == Phase::waiting_for_tams ? 0.0 : static_cast<double>(std::max(0LL, step_ - 1)) * cfg_.step_period_s;
  return {{"tsswarm_version", TSSWARM_VERSION},
          {"kind", "coordinator"},
          {"name", cfg_.name},
          {"source", cfg_.source},
          {"config", config_json(cfg_)},
          {"seed", cfg_.seed},
          {"status", status_},
          {"robots", nullptr},
          {"step_s", cfg_.step_period_s},
          {"steps", step_},
          {"experiment_time_s", exp_t},
          {"wall_time_s", phase_ == Phase::waiting_for_tams ? 0.0 : wall_ - started_wall_s_},
          {"notebook", nb_.path().string()},
          {"tams", std::move(tams)},
          {"task_sequencing", task_sequencing_json(*exp_, cfg_.type)},
          {"counters",
           {{"reports", counters_.reports},
            {"corrupt_messages", counters_.corrupt_messages},
            {"other_messages", counters_.other_messages},
            {"unknown_sources", counters_.unknown_sources},
            {"reboots", counters_.reboots},
            {"vanished", counters_.vanished},
            {"transmit_failures", counters_.transmit_failures},
            {"robot_bytes", counters_.robot_bytes},
            {"missed_bytes", counters_.missed_bytes},
            {"xbee_frames_in", lc.frames_in},
            {"xbee_frames_out", lc.frames_out},
            {"xbee_checksum_errors", lc.checksum_errors},
            {"xbee_framing_errors", lc.framing_errors},
            {"xbee_unparsable_frames", lc.unparsable_frames},
            {"xbee_unmatched_responses", lc.unmatched_responses},
            {"xbee_at_timeouts", lc.at_timeouts},
            {"xbee_transmit_retries", lc.transmit_retries},
            {"xbee_transmit_failures", lc.transmit_failures}}}};
}

void Coordinator::write_results() { write_json_file(cfg_.results, results()); }

}  // namespace tsswarm::coordinator
