// The two executables as processes: tsswarm-pic-peer (what helper D2's
// end-to-end test runs) and tsswarm-calibrate-proximity against the real
// firmware logic with an operator scripted through its stdin/stdout.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "link_test_util.hpp"
#include "tsswarm/lb/link/proximity_calibration.hpp"

extern char** environ;

namespace tsswarm::lb::test {
namespace {

class Child {
 public:
  explicit Child(std::vector<std::string> argv) {
    int in[2], out[2];
    EXPECT_EQ(pipe2(in, O_CLOEXEC), 0);
    EXPECT_EQ(pipe2(out, O_CLOEXEC), 0);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    std::vector<char*> args;
    for (auto& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    EXPECT_EQ(posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ), 0) << argv[0];
    posix_spawn_file_actions_destroy(&fa);
    ::close(in[0]);
    ::close(out[1]);
    in_ = in[1];
    out_ = out[0];
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(in_);
    ::close(out_);
  }
  // The next line of its stdout, waiting at most timeout_ms.
  std::optional<std::string> line(int timeout_ms) {
    for (;;) {
      const auto nl = buf_.find('\n');
      if (nl != std::string::npos) {
        std::string l = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return l;
      }
      pollfd pf{out_, POLLIN, 0};
      if (::poll(&pf, 1, timeout_ms) <= 0) return std::nullopt;
      char b[512];
      const ssize_t r = ::read(out_, b, sizeof b);
      if (r <= 0) return std::nullopt;
      buf_.append(b, static_cast<std::size_t>(r));
    }
  }
  void say(const std::string& s) { ASSERT_EQ(::write(in_, s.data(), s.size()), static_cast<ssize_t>(s.size())); }
  void signal(int sig) { ::kill(pid_, sig); }
  // Exit status, or -1 if it did not exit within timeout_ms.
  int wait(int timeout_ms) {
    for (int t = 0; t < timeout_ms; t += 10) {
      int st = 0;
      if (::waitpid(pid_, &st, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      ::usleep(10000);
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int in_ = -1, out_ = -1;
  std::string buf_;
};

TEST(LbLinkTools, PicPeerServesTheFirmwareOnAPtyAndReportsOnSigterm) {
  Child peer({TSSWARM_PIC_PEER_EXE, "--build-id", "0badcafe", "--reflected", "9,8,7,6,5,4,3,2", "--max-seconds", "60"});
  const auto path = peer.line(5000);
  ASSERT_TRUE(path.has_value());
  ASSERT_EQ(path->rfind("/dev/pts/", 0), 0u) << *path;
  SerialPort port(SerialConfig{*path});
  LinkClientConfig cc = test_client_config();
  cc.expected_firmware_build_id = 0x0BADCAFEu;
  EpuckLinkClient client(port, cc);
  client.connect();
  for (int i = 0; i < 5; ++i) {
    client.sense(kTestWaitMs);
    client.command().left_sps = 222;
    client.act();
  }
  EXPECT_EQ(client.reflected()[0], 9u);
  client.stop();
  peer.signal(SIGTERM);
  std::vector<std::string> lines;
  while (auto l = peer.line(5000)) lines.push_back(*l);
  EXPECT_EQ(peer.wait(5000), 0);
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "event started"), lines.end());
  EXPECT_NE(std::find(lines.begin(), lines.end(), "event stopped"), lines.end());
  EXPECT_EQ(lines.back().rfind("final started=0 left_sps=0 right_sps=0 ring=0x00 actuators=5 ", 0), 0u)
      << lines.back();
}

TEST(LbLinkTools, CalibrateProximityWritesTheFileFollowingItsSteps) {
  PicPeer peer;
  const std::array<std::uint16_t, 8> none = {30, 31, 32, 33, 34, 35, 36, 37};
  const std::array<std::uint16_t, 8> contact = {2900, 2800, 2700, 2600, 2500, 2400, 2300, 2200};
  peer.set_reflected(none);
  const std::string out = ::testing::TempDir() + "calprox_" + std::to_string(::getpid()) + ".toml";
  Child tool({TSSWARM_CALIBRATE_PROXIMITY_EXE, "--device", peer.device_path(), "--out", out, "--samples", "2",
              "--period-ms", "25"});
  int steps = 0;
  while (auto l = tool.line(10000)) {
    if (l->rfind("Step ", 0) != 0) continue;
    const int k = std::stoi(l->substr(5));
    ++steps;
    std::array<std::uint16_t, 8> r = none;
    if (k >= 2) r[static_cast<std::size_t>(k - 2)] = contact[static_cast<std::size_t>(k - 2)];
    peer.set_reflected(r);
    tool.say("\n");
  }
  EXPECT_EQ(tool.wait(10000), 0);
  EXPECT_EQ(steps, 9);
  const auto cal = load_proximity_calibration(out);
  EXPECT_EQ(cal.no_obstacle, none);
  EXPECT_EQ(cal.contact, contact);
  std::remove(out.c_str());
  // it stopped the session when done
  EXPECT_TRUE(peer.wait_until([](const PicPeerState& s) { return !s.started; }, kPeerTimeoutMs));
}

TEST(LbLinkTools, CalibrateProximityUsageErrors) {
  Child tool({TSSWARM_CALIBRATE_PROXIMITY_EXE, "--device", "/dev/null"});
  EXPECT_EQ(tool.wait(5000), 2);
  Child tool2({TSSWARM_CALIBRATE_PROXIMITY_EXE, "--device", "/nonexistent/tty", "--out", "/tmp/x.toml"});
  EXPECT_EQ(tool2.wait(5000), 1);
}

}  // namespace
}  // namespace tsswarm::lb::test
