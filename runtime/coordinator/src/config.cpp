#include "tsswarm/coordinator/config.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "tsswarm/coordinator/serial_port.hpp"
#include "tsswarm/experiment/task_draw.hpp"

namespace tsswarm::coordinator {
namespace {

class Reader {
 public:
  Reader(const toml::table& root, std::string source) : root_(root), source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    std::string where = source_;
    if (const toml::node* n = root_.at_path(key).node()) {
      const auto& b = n->source().begin;
      if (b.line > 0) where += ":" + std::to_string(b.line);
    }
    throw ConfigError(where + ": " + key + ": " + msg);
  }

  const toml::node* node(const std::string& key) {
    seen_.insert(key);
    return root_.at_path(key).node();
  }

  void str(const std::string& key, std::string& out) {
    if (const auto* n = node(key)) {
      if (!n->is_string()) fail(key, "must be a string");
      out = n->as_string()->get();
    }
  }
  void num(const std::string& key, double& out) {
    if (const auto* n = node(key)) {
      if (n->is_integer()) out = static_cast<double>(n->as_integer()->get());
      else if (n->is_floating_point()) out = n->as_floating_point()->get();
      else fail(key, "must be a number");
      if (!std::isfinite(out)) fail(key, "must be finite");
    }
  }
  void integer(const std::string& key, long long& out) {
    if (const auto* n = node(key)) {
      if (!n->is_integer()) fail(key, "must be an integer");
      out = n->as_integer()->get();
    }
  }
  void boolean(const std::string& key, bool& out) {
    if (const auto* n = node(key)) {
      if (!n->is_boolean()) fail(key, "must be true or false");
      out = n->as_boolean()->get();
    }
  }
  void positive(const std::string& key, double& out) {
    num(key, out);
    if (!(out > 0)) fail(key, "must be > 0 (it is " + std::to_string(out) + ")");
  }
  void count(const std::string& key, int& out, long long lo, long long hi) {
    long long v = out;
    integer(key, v);
    if (v < lo || v > hi) fail(key, "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + " (it is " + std::to_string(v) + ")");
    out = static_cast<int>(v);
  }

  // Every key of the file must be one we read.
  void check_unknown() const {
    for (const auto& [section, v] : root_) {
      const std::string s(section.str());
      if (s == "name") continue;
      if (!v.is_table()) fail(s, "unknown key (the file has the sections [serial], [experiment], [coordinator], [notebook] and the key name)");
      for (const auto& [k, unused] : *v.as_table()) {
        (void)unused;
        const std::string key = s + "." + std::string(k.str());
        if (!seen_.count(key)) fail(key, "unknown key");
      }
    }
  }

  std::set<std::string> seen_;

 private:
  const toml::table& root_;
  std::string source_;
};

}  // namespace

Config parse_config(const std::string& text, const std::string& source) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(m.str());
  }
  Config c;
  c.source = source;
  Reader r(root, source);
  if (const auto* n = root.get("name")) {
    if (!n->is_string()) r.fail("name", "must be a string");
    c.name = n->as_string()->get();
  }
  r.str("serial.port", c.port);
  long long baud = c.baud;
  r.integer("serial.baud", baud);
  if (baud <= 0 || !SerialPort::baud_supported(static_cast<unsigned>(baud)))
    r.fail("serial.baud", "unsupported baud rate " + std::to_string(baud) + " (1200 ... 230400, XBee default 9600)");
  c.baud = static_cast<unsigned>(baud);

  r.str("experiment.type", c.type);
  if (c.type != "mark1" && c.type != "mark2")
    r.fail("experiment.type", "unknown experiment \"" + c.type + "\" (known: mark1, mark2)");
  long long seed = static_cast<long long>(c.seed);
  r.integer("experiment.seed", seed);
  if (seed < 0) r.fail("experiment.seed", "must be >= 0");
  c.seed = static_cast<std::uint64_t>(seed);
  const auto* tams = r.node("experiment.tams");
  if (!tams) r.fail("experiment.tams", "missing: the node identifiers (NI) of the TAMs, in experiment order, e.g. [\"TAM1\", \"TAM2\", \"TAM3\"]");
  if (!tams->is_array()) r.fail("experiment.tams", "must be a list of node identifiers");
  std::set<std::string> unique;
  for (const auto& e : *tams->as_array()) {
    if (!e.is_string()) r.fail("experiment.tams", "every element must be a string (a node identifier)");
    const std::string ni = e.as_string()->get();
    if (ni.empty() || ni.size() > 20) r.fail("experiment.tams", "\"" + ni + "\": a node identifier has 1 to 20 characters");
    if (ni == "COORD") r.fail("experiment.tams", "\"COORD\" is the coordinator's own node identifier");
    if (!unique.insert(ni).second) r.fail("experiment.tams", "\"" + ni + "\" is listed twice");
    c.tams.push_back(ni);
  }
  c.m = static_cast<int>(c.tams.size());
  if (c.m < 1 || c.m > experiment::kMaxTasks)
    r.fail("experiment.tams", "Mark I needs 1 to " + std::to_string(experiment::kMaxTasks) + " TAMs (it lists " + std::to_string(c.m) + ")");
  int m = c.m;
  r.count("experiment.m", m, 1, experiment::kMaxTasks);
  if (m != c.m) r.fail("experiment.m", "is " + std::to_string(m) + " but experiment.tams lists " + std::to_string(c.m) + " TAMs");
  r.positive("experiment.task_duration_s", c.task_duration_s);
  r.count("experiment.target_sequences", c.target_sequences, 1, 1000000);
  r.num("experiment.duration_s", c.duration_s);
  if (c.duration_s < 0) r.fail("experiment.duration_s", "must be >= 0 (0 = no cap)");

  r.positive("coordinator.step_period_s", c.step_period_s);
  r.positive("coordinator.report_period_s", c.report_period_s);
  r.positive("coordinator.discovery_period_s", c.discovery_period_s);
  r.positive("coordinator.at_timeout_s", c.at_timeout_s);
  r.count("coordinator.at_retries", c.at_retries, 0, 100);
  r.positive("coordinator.transmit_timeout_s", c.transmit_timeout_s);
  r.count("coordinator.transmit_retries", c.transmit_retries, 0, 100);
  r.positive("coordinator.nd_window_s", c.nd_window_s);
  r.positive("coordinator.resend_backoff_s", c.resend_backoff_s);
  r.num("coordinator.greeting_poll_s", c.greeting_poll_s);
  if (c.greeting_poll_s < 0) r.fail("coordinator.greeting_poll_s", "must be >= 0 (0 = no polling)");
  r.boolean("coordinator.shutdown_tams_at_end", c.shutdown_tams_at_end);

  r.str("notebook.path", c.notebook);
  r.str("notebook.results", c.results);
  r.str("notebook.batch_results", c.batch_results);
  if (c.notebook.empty()) r.fail("notebook.path", "must not be empty");
  if (c.results.empty()) r.fail("notebook.results", "must not be empty");
  r.check_unknown();
  return c;
}

Config load_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string() + ": cannot read the configuration file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_config(s.str(), path.string());
}

nlohmann::json identity_json(const Config& c) {
  return {{"type", c.type},
          {"seed", c.seed},
          {"tams", c.tams},
          {"m", c.m},
          {"task_duration_s", c.task_duration_s},
          {"target_sequences", c.target_sequences},
          {"step_period_s", c.step_period_s}};
}

nlohmann::json config_json(const Config& c) {
  nlohmann::json e = identity_json(c);
  e["duration_s"] = c.duration_s;
  return {{"name", c.name},
          {"serial", {{"port", c.port}, {"baud", c.baud}}},
          {"experiment", e},
          {"coordinator",
           {{"step_period_s", c.step_period_s},
            {"report_period_s", c.report_period_s},
            {"discovery_period_s", c.discovery_period_s},
            {"at_timeout_s", c.at_timeout_s},
            {"at_retries", c.at_retries},
            {"transmit_timeout_s", c.transmit_timeout_s},
            {"transmit_retries", c.transmit_retries},
            {"nd_window_s", c.nd_window_s},
            {"resend_backoff_s", c.resend_backoff_s},
            {"greeting_poll_s", c.greeting_poll_s},
            {"shutdown_tams_at_end", c.shutdown_tams_at_end}}},
          {"notebook", {{"path", c.notebook}, {"results", c.results}, {"batch_results", c.batch_results}}}};
}

}  // namespace tsswarm::coordinator
