// tsswarm-pic-peer: serves the real dsPIC firmware logic (PicPeer) on a
// pseudo-terminal, for end-to-end tests of tsswarm-robot.
//
//   tsswarm-pic-peer [--build-id HEX] [--reflected v0,...,v7] [--symlink PATH]
//                    [--max-seconds N] [--exit-on-stdin-eof 1]
//
// stdout, line by line (flushed):
//   1st line:  the pty path (e.g. /dev/pts/7), nothing else
//   then:      "event started" / "event stopped" when the session starts/stops,
//              "event hello" for each HELLO from the host
//   at exit:   "final started=0|1 left_sps=N right_sps=N ring=0xHH
//               actuators=N sensors=N hellos=N watchdog_fault=0|1"
// Runs until SIGTERM, SIGINT, --max-seconds (default 600) or, with
// --exit-on-stdin-eof 1, the end of standard input; exit status 0. Errors: message on stderr, status 1 (2 usage).
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "pic_peer.hpp"

namespace {
volatile sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  tsswarm::lb::test::PicPeerConfig cfg;
  std::string symlink_path;
  bool have_reflected = false;
  std::array<std::uint16_t, EPL_PROX_COUNT> reflected{};
  long max_seconds = 600;
  bool watch_stdin = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "tsswarm-pic-peer: " << a << " needs a value (options: --build-id HEX, --reflected v0,..,v7, "
                   "--symlink PATH, --max-seconds N, --exit-on-stdin-eof 1)\n";
      return 2;
    }
    const std::string v = argv[++i];
    try {
      if (a == "--build-id") {
        cfg.build_id = static_cast<std::uint32_t>(std::stoul(v, nullptr, 16));
      } else if (a == "--reflected") {
        std::stringstream ss(v);
        std::string item;
        std::size_t k = 0;
        while (std::getline(ss, item, ',')) {
          if (k >= reflected.size()) throw std::invalid_argument("more than 8 values");
          reflected[k++] = static_cast<std::uint16_t>(std::stoul(item));
        }
        if (k != reflected.size()) throw std::invalid_argument("expected 8 values");
        have_reflected = true;
      } else if (a == "--symlink") {
        symlink_path = v;
      } else if (a == "--exit-on-stdin-eof") {
        watch_stdin = v == "1";
      } else if (a == "--max-seconds") {
        max_seconds = std::stol(v);
      } else {
        std::cerr << "tsswarm-pic-peer: unknown option " << a << "\n";
        return 2;
      }
    } catch (const std::exception& e) {
      std::cerr << "tsswarm-pic-peer: " << a << " " << v << ": " << e.what() << "\n";
      return 2;
    }
  }
  struct sigaction sa{};
  sa.sa_handler = on_signal;
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
  try {
    tsswarm::lb::test::PicPeer peer(cfg);
    if (have_reflected) peer.set_reflected(reflected);
    if (!symlink_path.empty()) {
      ::unlink(symlink_path.c_str());
      if (::symlink(peer.device_path().c_str(), symlink_path.c_str()) != 0) {
        std::cerr << "tsswarm-pic-peer: symlink " << symlink_path << ": " << std::strerror(errno) << "\n";
        return 1;
      }
    }
    std::cout << peer.device_path() << std::endl;
    const auto t0 = std::chrono::steady_clock::now();
    bool started = false;
    std::uint64_t hellos = 0;
    const bool stdin_open = watch_stdin;
    while (!g_stop) {
      pollfd pf{0, POLLIN, 0};
      if (stdin_open && ::poll(&pf, 1, 20) > 0) {
        char buf[64];
        const ssize_t r = ::read(0, buf, sizeof buf);
        if (r <= 0) break;  // end of standard input: the test harness is gone
      } else if (!stdin_open) {
        ::usleep(20000);
      }
      const auto st = peer.state();
      for (; hellos < st.hellos_in; ++hellos) std::cout << "event hello" << std::endl;
      if (st.started != started) {
        started = st.started;
        std::cout << (started ? "event started" : "event stopped") << std::endl;
      }
      if (max_seconds > 0 && std::chrono::steady_clock::now() - t0 > std::chrono::seconds(max_seconds)) break;
    }
    const auto st = peer.state();
    std::printf("final started=%d left_sps=%d right_sps=%d ring=0x%02X actuators=%llu sensors=%llu hellos=%llu "
                "watchdog_fault=%d\n",
                st.started ? 1 : 0, st.out.left_sps, st.out.right_sps, st.out.ring_leds,
                static_cast<unsigned long long>(st.actuator_frames), static_cast<unsigned long long>(st.sensor_frames),
                static_cast<unsigned long long>(st.hellos_in), st.out.fault ? 1 : 0);
    std::fflush(stdout);
    if (!symlink_path.empty()) ::unlink(symlink_path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-pic-peer: " << e.what() << "\n";
    return 1;
  }
}
