#pragma once
// SIGINT / SIGTERM handling for the robot executable. The handler only sets a
// flag (async-signal-safe); the loop checks it before each sleep and after
// each wake-up (clock_nanosleep returns early on a signal), stops the robot
// and exits. A second signal while stopping ends the process at once
// (_exit(128 + signal)); the dsPIC's watchdog then stops the wheels, as it
// does after a crash or kill -9.
#include <csignal>

namespace tsswarm::runtime::robot {

// Installs the handler for SIGINT and SIGTERM (no SA_RESTART) and ignores
// SIGPIPE. Call once from main.
void install_shutdown_handlers();
// True once SIGINT or SIGTERM arrived (or request_shutdown was called).
bool shutdown_requested();
// The signal that asked for the stop (0 = none or request_shutdown).
int shutdown_signal();
// Sets the flag from normal code (tests, max_steps).
void request_shutdown();
// Clears the flag (tests).
void reset_shutdown_flag();

}  // namespace tsswarm::runtime::robot
