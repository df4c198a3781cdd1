#include "fake_rig.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <fstream>

namespace tsswarm::coordinator::test {

std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (auto& ch : name)
    if (ch == '/') ch = '_';
  const auto d = std::filesystem::temp_directory_path() / ("tsswarm-coordinator-tests-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

Config test_config(const std::filesystem::path& dir, int m) {
  Config cf;
  cf.source = "test";
  cf.name = "test-lab";
  cf.port = "memory";
  cf.seed = 7;
  for (int k = 0; k < m; ++k) cf.tams.push_back("TAM" + std::to_string(k + 1));
  cf.m = m;
  cf.task_duration_s = 0.5;
  cf.target_sequences = 2;
  cf.nd_window_s = 2.0;
  cf.discovery_period_s = 10.0;
  cf.transmit_timeout_s = 0.5;
  cf.resend_backoff_s = 0.5;
  cf.notebook = (dir / "notebook.jsonl").string();
  cf.results = (dir / "results.json").string();
  cf.batch_results = (dir / "runs.jsonl").string();
  return cf;
}

Rig::Rig(Config config, bool with_tams) : cfg(std::move(config)) {
  for (int k = 0; k < cfg.m; ++k) {
    FakeTam f;
    f.address = tam_address(k);
    f.ni = cfg.tams[static_cast<std::size_t>(k)];
    tams.push_back(f);
    if (with_tams) xbee.nodes.push_back({f.address, f.ni});
  }
  xbee.on_transmit = [this](std::uint64_t dest, const std::vector<std::uint8_t>& p) {
    for (auto& f : tams) {
      if (f.address != dest) continue;
      if (!f.alive) return false;
      if (auto reply = f.receive(p)) outbox.push_back({f.address, *reply});
      return true;
    }
    return false;
  };
}

Rig::~Rig() = default;

bool Rig::open() {
  c.reset();
  nb.reset();
  const auto previous = Notebook::read(cfg.notebook);
  nb = std::make_unique<Notebook>(cfg.notebook);
  c = std::make_unique<Coordinator>(cfg, pipe.a(), *nb);
  return c->open(previous, t, wall0 + t);
}

void Rig::crash() {
  c.reset();
  nb.reset();
  // What was on the wire for the dead coordinator is lost.
  std::array<std::uint8_t, 4096> buf{};
  while (pipe.a().read(buf, std::chrono::milliseconds(0)) > 0) {
  }
}

void Rig::step(double dt) {
  if (c) c->tick(t, wall0 + t);
  xbee.pump();
  if (t >= next_periodic) {
    next_periodic = t + cfg.report_period_s;
    for (auto& f : tams)
      if (f.alive) outbox.push_back({f.address, f.state()});
  }
  auto out = std::move(outbox);
  outbox.clear();
  for (const auto& [src, payload] : out) {
    bool alive = true;
    for (const auto& f : tams)
      if (f.address == src) alive = f.alive;
    if (alive) xbee.receive_from(src, payload);
  }
  t += dt;
}

void Rig::run(double seconds, double dt) {
  const double end = t + seconds;
  while (t < end) step(dt);
}

std::uint8_t Rig::do_task(int k, std::uint8_t id, int count) {
  enter(k);
  if (!run_until([&] { return tam(k).ir_byte == TAM_ROBOT_HELLO; }, 30)) return 0;
  std::uint8_t verdict = 0;
  double next_send = t;
  run_until(
      [&] {
        if (tam(k).ir_byte == TAM_ROBOT_RIGHT || tam(k).ir_byte == TAM_ROBOT_WRONG || tam(k).ir_byte == TAM_ROBOT_DONE) {
          verdict = *tam(k).ir_byte;
          return true;
        }
        if (t >= next_send) {
          const bool working = tam(k).ir_byte == TAM_ROBOT_WORKING;
          robot_sends(k, count >= 0 && working ? tam_robot_count_byte(id, static_cast<std::uint8_t>(count)) : id);
          next_send = t + 0.1;
        }
        return false;
      },
      30);
  leave(k);
  run_until([&] { return !tam(k).ir_byte.has_value(); }, 30);
  return verdict;
}

std::vector<nlohmann::json> Rig::notebook_lines() const { return Notebook::read(cfg.notebook); }

std::vector<nlohmann::json> Rig::events(const std::string& name) const {
  std::vector<nlohmann::json> out;
  for (auto& l : notebook_lines())
    if (l.value("event", "") == name) out.push_back(l);
  return out;
}

}  // namespace tsswarm::coordinator::test
