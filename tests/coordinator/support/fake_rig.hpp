#pragma once
// A coordinator wired to the scripted XBee on an in-memory pipe, with model
// TAMs behind it and a fake clock: each step() ticks the coordinator at the
// fake time, lets the XBee answer and carries the TAMs' replies back.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "fake_tam.hpp"
#include "scripted_xbee.hpp"
#include "tsswarm/coordinator/coordinator.hpp"
#include "tsswarm/protocol/tam_robot.h"

namespace tsswarm::coordinator::test {

// A fresh folder under the build's temp dir, named after the running test.
std::filesystem::path test_dir();

// The TAMs' addresses: 0x0013A200417D1300 + k (bytes that need escaping included).
inline std::uint64_t tam_address(int k) { return 0x0013A200417D1301ull + static_cast<std::uint64_t>(k); }

Config test_config(const std::filesystem::path& dir, int m = 3);

struct Rig {
  explicit Rig(Config c, bool with_tams = true);
  ~Rig();

  // (Re)creates the coordinator on the same notebook: as after a restart.
  // Returns what open() returned (true = resumed).
  bool open();
  void crash();  // the coordinator vanishes without a word
  void step(double dt = 0.01);
  void run(double seconds, double dt = 0.01);
  // Steps until `pred` holds; false after `max_s` seconds.
  template <class P>
  bool run_until(P pred, double max_s) {
    const double end = t + max_s;
    while (t < end) {
      if (pred()) return true;
      step();
    }
    return pred();
  }
  void report(int k) { outbox.push_back({tams[static_cast<std::size_t>(k)].address, tams[static_cast<std::size_t>(k)].state()}); }
  FakeTam& tam(int k) { return tams[static_cast<std::size_t>(k)]; }
  void enter(int k) {
    tam(k).present = true;
    report(k);
  }
  void leave(int k) {
    tam(k).present = false;
    report(k);
  }
  void robot_sends(int k, std::uint8_t b) {
    tam(k).robot_sends(b);
    report(k);
  }
  // A robot with `id` does the task at TAM k: enters, waits for HELLO, sends
  // its ID (every 100 ms, as a robot does), waits for the verdict, leaves.
  // Returns the verdict byte (0 if none came within 30 s).
  // `count` >= 0: a Mark II robot, which sends its count byte
  // (tam_robot_count_byte) once the booth says WORKING.
  std::uint8_t do_task(int k, std::uint8_t id, int count = -1);
  bool started() const { return c && c->phase() != Phase::waiting_for_tams; }
  std::vector<nlohmann::json> notebook_lines() const;
  std::vector<nlohmann::json> events(const std::string& name) const;

  Config cfg;
  MemoryPipe pipe;
  ScriptedXbee xbee{pipe.b()};
  std::vector<FakeTam> tams;
  std::vector<std::pair<std::uint64_t, std::vector<std::uint8_t>>> outbox;
  std::unique_ptr<Notebook> nb;
  std::unique_ptr<Coordinator> c;
  double t = 100.0;              // fake monotonic clock, s
  double wall0 = 1.8e9;          // fake wall clock at t = 0
  double next_periodic = 0;      // the TAMs' 10 s state reports
};

}  // namespace tsswarm::coordinator::test
