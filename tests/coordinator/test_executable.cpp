// End to end with the real executable: tsswarm-coordinator on the slave end
// of a pseudo-terminal; on the master end the test's model of the XBee mesh
// (scripted XBee + model TAMs speaking tam_coord.h) and a robot doing the
// tasks in the hidden order. Real time, a few seconds. Also: --help, a bad
// configuration, Ctrl-C and resuming, and scripts/plot-results.py reading
// the results file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "support/fake_rig.hpp"
#include "support/fd_stream.hpp"

namespace tsswarm::coordinator::test {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The executable's exit status and output.
struct Child {
  pid_t pid = -1;
  std::string out_path;
  int wait_for(double timeout_s) {
    const double end = now_s() + timeout_s;
    int st = 0;
    while (now_s() < end) {
      const pid_t r = ::waitpid(pid, &st, WNOHANG);
      if (r == pid) {
        pid = -1;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &st, 0);
    pid = -1;
    return -1;
  }
  std::string output() const {
    std::ifstream in(out_path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  ~Child() {
    if (pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);
    }
  }
};

Child spawn(const std::vector<std::string>& args, const std::filesystem::path& out) {
  Child c;
  c.out_path = out.string();
  c.pid = ::fork();
  if (c.pid == 0) {
    const int fd = ::open(c.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    std::string exe = TSSWARM_COORDINATOR_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  return c;
}

// The radio and the TAMs on the pty's master, in real time.
struct LiveMesh {
  explicit LiveMesh(int m) {
    for (int k = 0; k < m; ++k) {
      FakeTam f;
      f.address = tam_address(k);
      f.ni = "TAM" + std::to_string(k + 1);
      tams.push_back(f);
      xbee.nodes.push_back({f.address, f.ni});
    }
    xbee.on_transmit = [this](std::uint64_t dest, const std::vector<std::uint8_t>& p) {
      for (auto& f : tams)
        if (f.address == dest) {
          if (auto reply = f.receive(p)) outbox.push_back({f.address, *reply});
          return true;
        }
      return false;
    };
  }
  void pump() {
    xbee.pump();
    if (now_s() >= next_periodic) {
      next_periodic = now_s() + 1.0;
      for (auto& f : tams) outbox.push_back({f.address, f.state()});
    }
    for (const auto& [a, p] : outbox) xbee.receive_from(a, p);
    outbox.clear();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  template <class P>
  bool pump_until(P pred, double max_s) {
    const double end = now_s() + max_s;
    while (now_s() < end) {
      if (pred()) return true;
      pump();
    }
    return pred();
  }
  void report(int k) { outbox.push_back({tams[static_cast<std::size_t>(k)].address, tams[static_cast<std::size_t>(k)].state()}); }
  // The robot of Rig::do_task, in real time.
  std::uint8_t do_task(int k, std::uint8_t id) {
    auto& f = tams[static_cast<std::size_t>(k)];
    f.present = true;
    report(k);
    if (!pump_until([&] { return f.ir_byte == TAM_ROBOT_HELLO; }, 5)) return 0;
    double next_send = 0;
    std::uint8_t verdict = 0;
    pump_until(
        [&] {
          if (f.ir_byte == TAM_ROBOT_RIGHT || f.ir_byte == TAM_ROBOT_WRONG) {
            verdict = *f.ir_byte;
            return true;
          }
          if (now_s() >= next_send) {
            f.robot_sends(id);
            report(k);
            next_send = now_s() + 0.1;
          }
          return false;
        },
        5);
    f.present = false;
    report(k);
    pump_until([&] { return !f.ir_byte.has_value(); }, 1);
    return verdict;
  }
  Pty pty;
  FdStream master{pty.master};
  ScriptedXbee xbee{master};
  std::vector<FakeTam> tams;
  std::vector<std::pair<std::uint64_t, std::vector<std::uint8_t>>> outbox;
  double next_periodic = 0;
};

std::filesystem::path write_config(const std::filesystem::path& dir, const std::string& port, int target) {
  const auto path = dir / "lab.toml";
  std::ofstream out(path);
  out << "name = \"e2e-lab\"\n[serial]\nport = \"" << port << "\"\nbaud = 9600\n"
      << "[experiment]\ntype = \"mark1\"\nseed = 3\ntams = [\"TAM1\", \"TAM2\", \"TAM3\"]\n"
      << "task_duration_s = 0.3\ntarget_sequences = " << target << "\n"
      << "[coordinator]\nnd_window_s = 0.5\ntransmit_timeout_s = 0.5\nreport_period_s = 1.0\n"
      << "[notebook]\npath = \"" << (dir / "nb.jsonl").string() << "\"\nresults = \"" << (dir / "results.json").string()
      << "\"\nbatch_results = \"" << (dir / "runs.jsonl").string() << "\"\n";
  return path;
}

// The hidden order as TAM indices, read from the notebook's start line.
std::vector<int> hidden_order(const std::filesystem::path& nb) {
  std::vector<int> order;
  for (const auto& l : Notebook::read(nb)) {
    if (l.value("event", "") != "experiment_started") continue;
    for (const auto& c : l["hidden_sequence"])
      for (const auto& t : l["tams"])
        if (t["colour"] == c) order.push_back(t["tam"].get<int>());
  }
  return order;
}

bool started(const std::filesystem::path& nb) { return !hidden_order(nb).empty(); }

TEST(CoordEndToEnd, TheExecutableRunsALabExperimentOverAPty) {
  const auto dir = test_dir();
  LiveMesh mesh(3);
  const auto cfg = write_config(dir, mesh.pty.slave_path, 1);
  auto child = spawn({cfg.string()}, dir / "out.txt");
  ASSERT_TRUE(mesh.pump_until([&] { return started(dir / "nb.jsonl"); }, 8)) << child.output();
  const auto order = hidden_order(dir / "nb.jsonl");
  ASSERT_EQ(order.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_FALSE(mesh.tams[static_cast<std::size_t>(k)].boot);
  EXPECT_EQ(mesh.do_task(order[1], 21), TAM_ROBOT_WRONG);
  for (const int k : order) ASSERT_EQ(mesh.do_task(k, 20), TAM_ROBOT_RIGHT) << child.output();
  int code = -1;
  mesh.pump_until(
      [&] {
        int st = 0;
        if (::waitpid(child.pid, &st, WNOHANG) == child.pid) {
          child.pid = -1;
          code = WEXITSTATUS(st);
          return true;
        }
        return false;
      },
      8);
  ASSERT_EQ(code, 0) << child.output();
  const auto out = child.output();
  EXPECT_NE(out.find("finished; 1 of 1 correct sequences"), std::string::npos) << out;
  EXPECT_NE(out.find("TAM 0 \"TAM1\" discovered"), std::string::npos) << out;
  std::ifstream in(dir / "results.json");
  const auto r = nlohmann::json::parse(in);
  EXPECT_EQ(r["task_sequencing"]["sequences"], 1);
  EXPECT_EQ(r["task_sequencing"]["tasks_wrong"], 1);
  EXPECT_EQ(r["task_sequencing"]["tasks_right"], 3);
  // The notebook has the whole dialogue.
  int entered = 0, bytes = 0, done = 0;
  for (const auto& l : Notebook::read(dir / "nb.jsonl")) {
    const std::string e = l.value("event", "");
    entered += e == "robot_entered";
    bytes += e == "robot_byte";
    done += e == "task_completed";
  }
  EXPECT_EQ(entered, 4);
  EXPECT_GE(bytes, 4);
  EXPECT_EQ(done, 4);

  // The same plotting as for simulated batches.
  const auto png = dir / "rtd.png";
  const std::string cmd = std::string(TSSWARM_PLOT_PYTHON) + " " + TSSWARM_SOURCE_DIR + "/scripts/plot-results.py rtd " +
                          (dir / "runs.jsonl").string() + " --print -o " + png.string() + " > " +
                          (dir / "plot.json").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::ifstream pj(dir / "plot.json");
  const auto plot = nlohmann::json::parse(pj);
  ASSERT_EQ(plot["rtd"].size(), 1u);
  EXPECT_EQ(plot["rtd"][0]["k"], 1);
  EXPECT_EQ(plot["rtd"][0]["rtd"]["1"][0][0], r["task_sequencing"]["time_to_1_s"]);
  EXPECT_EQ(plot["rtd"][0]["rtd"]["1"][0][1], 1.0);
}

TEST(CoordEndToEnd, CtrlCStopsAResumableRunAndTheNextStartResumesIt) {
  const auto dir = test_dir();
  LiveMesh mesh(3);
  const auto cfg = write_config(dir, mesh.pty.slave_path, 1);
  auto first = spawn({cfg.string()}, dir / "out1.txt");
  ASSERT_TRUE(mesh.pump_until([&] { return started(dir / "nb.jsonl"); }, 8)) << first.output();
  const auto order = hidden_order(dir / "nb.jsonl");
  ASSERT_EQ(mesh.do_task(order[0], 20), TAM_ROBOT_RIGHT);
  ::kill(first.pid, SIGINT);
  EXPECT_EQ(first.wait_for(5), 130) << first.output();
  EXPECT_NE(first.output().find("run the same command again to resume"), std::string::npos) << first.output();
  auto second = spawn({cfg.string()}, dir / "out2.txt");
  ASSERT_TRUE(mesh.pump_until([&] { return second.output().find("resumed the run") != std::string::npos; }, 5))
      << second.output();
  mesh.pump_until([&] { return false; }, 0.5);
  ASSERT_EQ(mesh.do_task(order[1], 20), TAM_ROBOT_RIGHT) << second.output();
  ASSERT_EQ(mesh.do_task(order[2], 20), TAM_ROBOT_RIGHT) << second.output();
  int code = -1;
  mesh.pump_until(
      [&] {
        int st = 0;
        if (::waitpid(second.pid, &st, WNOHANG) == second.pid) {
          second.pid = -1;
          code = WEXITSTATUS(st);
          return true;
        }
        return false;
      },
      8);
  EXPECT_EQ(code, 0) << second.output();
  std::ifstream in(dir / "results.json");
  EXPECT_EQ(nlohmann::json::parse(in)["task_sequencing"]["sequences"], 1);
}

TEST(CoordEndToEnd, HelpAndConfigurationErrors) {
  const auto dir = test_dir();
  auto help = spawn({"--help"}, dir / "help.txt");
  EXPECT_EQ(help.wait_for(5), 0);
  const auto h = help.output();
  for (const char* s : {"CONFIG", "--port", "--baud", "--seed", "--notebook", "--check", "resumes the run", "docs/coordinator.md"})
    EXPECT_NE(h.find(s), std::string::npos) << s << "\n" << h;
  {
    std::ofstream bad(dir / "bad.toml");
    bad << "[experiment]\ntams = [\"TAM1\"]\nseed = -4\n";
  }
  auto c = spawn({(dir / "bad.toml").string()}, dir / "bad.txt");
  EXPECT_EQ(c.wait_for(5), 2);
  EXPECT_NE(c.output().find((dir / "bad.toml").string() + ":3: experiment.seed: must be >= 0"), std::string::npos)
      << c.output();
  {
    std::ofstream ok(dir / "ok.toml");
    ok << "[serial]\nport = \"/nonexistent/ttyUSB9\"\n[experiment]\ntams = [\"TAM1\"]\n[notebook]\npath = \""
       << (dir / "nb.jsonl").string() << "\"\n";
  }
  auto d = spawn({(dir / "ok.toml").string()}, dir / "dev.txt");
  EXPECT_EQ(d.wait_for(5), 1);
  EXPECT_NE(d.output().find("/nonexistent/ttyUSB9: cannot open the XBee's serial port"), std::string::npos)
      << d.output();
}

}  // namespace
}  // namespace tsswarm::coordinator::test
