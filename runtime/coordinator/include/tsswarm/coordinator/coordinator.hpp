#pragma once
// The coordinator's core: drives real TAMs over the XBee link with the same
// experiment code as the simulator (experiment/, unchanged). Clock-injected:
// tick(now_s, wall_s) does everything that is due at monotonic time now_s
// (seconds, any origin) and stamps the notebook with wall_s (seconds since
// the Unix epoch); only main's loop reads real clocks.
//
//   waiting_for_tams  discovery (ND, repeated) until every TAM of the config
//                     is found and has reported its state (is-ready)
//   running           Experiment::init(seed, m) once, then a step every
//                     step_period_s; TAM reports become robot events
//   finished          target reached or time cap; results written
//
// Experiment time is the step index times the step period, so a run is a
// pure function of its seed and the step-stamped events in the notebook:
// open() replays a notebook that holds a run in progress into a fresh
// experiment (commands not sent), then the run goes on and the TAMs get
// their commanded state again.
#include <cstdint>
#include <map>
#include <memory>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tsswarm/coordinator/config.hpp"
#include "tsswarm/coordinator/notebook.hpp"
#include "tsswarm/coordinator/tam_registry.hpp"
#include "tsswarm/coordinator/xbee_client.hpp"
#include "tsswarm/experiment/mark1_experiment.hpp"
#include "tsswarm/experiment/mark2_experiment.hpp"

namespace tsswarm::coordinator {

enum class Phase { waiting_for_tams, running, finished };

// A notebook that cannot be resumed by this configuration.
struct RecoveryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CoordinatorCounters {
  std::uint64_t reports = 0;           // CURRENT_STATE messages taken
  std::uint64_t corrupt_messages = 0;  // good XBee frames with a malformed TAM message
  std::uint64_t other_messages = 0;    // well-formed messages that are not a state (DIAGNOSTICS)
  std::uint64_t unknown_sources = 0;   // packets from a node not in the config
  std::uint64_t reboots = 0;
  std::uint64_t vanished = 0;
  std::uint64_t transmit_failures = 0;
  std::uint64_t robot_bytes = 0;       // new bytes delivered to the experiment
  std::uint64_t missed_bytes = 0;      // bytes the TAM counted but no report carried
};

class Coordinator {
 public:
  Coordinator(const Config& c, ByteStream& link, Notebook& notebook, std::ostream* progress = nullptr);
  ~Coordinator();
  Coordinator(const Coordinator&) = delete;
  Coordinator& operator=(const Coordinator&) = delete;

  // Before the first tick. `previous` is what the notebook held (empty for a
  // new one): a run in progress is replayed and resumed (returns true); a
  // notebook of another experiment or of a finished run throws RecoveryError.
  bool open(const std::vector<nlohmann::json>& previous, double now_s, double wall_s);
  void tick(double now_s, double wall_s);
  // Ctrl-C: notes the stop in the notebook and writes the results so far
  // (status "interrupted"); the run can be resumed from the notebook.
  void stop(double now_s, double wall_s);

  Phase phase() const { return phase_; }
  // Finished, and the last commands delivered (or given up on).
  bool done() const { return phase_ == Phase::finished && drained_; }
  bool finished() const { return phase_ == Phase::finished; }
  // Monotonic time of the next step (or of the next look at the link).
  double next_due_s() const;
  // The experiment's next step index and the experiment time it stands for.
  long long step() const { return step_; }
  double experiment_time_s() const;
  const TamRegistry& tams() const { return registry_; }
  const experiment::SequencingExperiment& experiment() const { return *exp_; }
  const CoordinatorCounters& counters() const { return counters_; }
  const XbeeCounters& link_counters() const { return client_.counters(); }
  // A fatal problem with the XBee itself ("" if none): main exits with it.
  const std::string& xbee_error() const { return xbee_error_; }
  const std::string& status() const { return status_; }
  nlohmann::json results() const;

 private:
  class Port;
  struct Event {
    enum Kind { entered, left, byte } kind;
    int tam;
    std::uint8_t value = 0;
    std::uint8_t count = 0;
  };

  void log(const std::string& event, nlohmann::json fields = nlohmann::json::object());
  void say(const std::string& line);
  void query_xbee();
  void on_node(const xbee::NodeInfo& n);
  void on_receive(const xbee::ReceivePacket& p);
  void handle_report(int k, const TamStateReport& r);
  void start();
  void run_steps();
  void do_step();
  void deliver(const Event& e);
  void finish(const std::string& status);
  void drain();
  void check_vanished();
  void poll_greetings();
  void flush_commands();
  void send_command(int k, bool leds);
  void command_colour(int tam, hal::Colour c);
  void command_byte(int tam, std::optional<std::uint8_t> b);
  void write_results();

  Config cfg_;
  Notebook& nb_;
  std::ostream* progress_;
  XbeeClient client_;
  TamRegistry registry_;
  std::unique_ptr<Port> port_;
  std::unique_ptr<experiment::SequencingExperiment> exp_;  // Mark1Experiment or Mark2Experiment

  Phase phase_ = Phase::waiting_for_tams;
  std::string status_ = "waiting for TAMs";
  std::string xbee_error_;
  bool drained_ = false;
  double finished_at_s_ = 0;
  bool replaying_ = false;   // no notebook lines, no transmits
  bool quiet_commands_ = false;
  double now_ = 0, wall_ = 0;
  double opened_s_ = 0;
  double next_nd_s_ = 0;
  long long step_ = 0;       // index of the next step
  long long step0_ = 0;      // step index at clock0_
  double clock0_s_ = 0;      // monotonic time of step step0_
  long long steps_per_alive_ = 100;
  double started_wall_s_ = 0;
  std::vector<Event> pending_;
  std::vector<int> booth_completed_;
  int sequences_seen_ = 0;
  CoordinatorCounters counters_;
  std::set<std::string> unknown_nodes_;
  std::set<std::uint64_t> unknown_sources_;
};

}  // namespace tsswarm::coordinator
