#include "tsswarm/runtime/robot/shutdown_signal.hpp"

#include <unistd.h>

namespace tsswarm::runtime::robot {

namespace {

volatile std::sig_atomic_t g_stop = 0;
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_stop != 0 && g_signal != 0) _exit(128 + sig);  // second signal: give up at once
  g_signal = sig;
  g_stop = 1;
}

}  // namespace

void install_shutdown_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  struct sigaction ign {};
  ign.sa_handler = SIG_IGN;
  sigemptyset(&ign.sa_mask);
  sigaction(SIGPIPE, &ign, nullptr);
}

bool shutdown_requested() { return g_stop != 0; }
int shutdown_signal() { return static_cast<int>(g_signal); }
void request_shutdown() { g_stop = 1; }
void reset_shutdown_flag() {
  g_stop = 0;
  g_signal = 0;
}

}  // namespace tsswarm::runtime::robot
