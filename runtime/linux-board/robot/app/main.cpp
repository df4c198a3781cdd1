// tsswarm-robot: the robot executable (docs/runtime/robot.md). Reads the
// configuration, builds the real devices and the controller, runs the 100 ms
// loop until SIGINT/SIGTERM (or robot.max_steps), then stops the robot:
// wheels 0, LEDs off, emitters off, STOP to the dsPIC.
//
//   tsswarm-robot [--config FILE] [--id N | --hostname NAME] [--steps N] [--check-config]
//
// Exit status: 0 after a clean stop, 1 bad configuration or arguments,
// 2 a device could not be opened, 3 the controller failed.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "tsswarm/lb/link/link_error.hpp"
#include "tsswarm/runtime/robot/board_robot.hpp"
#include "tsswarm/runtime/robot/config.hpp"
#include "tsswarm/runtime/robot/controller_factory.hpp"
#include "tsswarm/runtime/robot/log.hpp"
#include "tsswarm/runtime/robot/runtime.hpp"
#include "tsswarm/runtime/robot/shutdown_signal.hpp"
#include "tsswarm/runtime/robot/step_loop.hpp"

namespace rr = tsswarm::runtime::robot;

namespace {

constexpr const char* kUsage =
    "usage: tsswarm-robot [--config FILE] [--id N | --hostname NAME] [--steps N] [--check-config]\n"
    "  --config FILE    robot configuration (default /etc/tsswarm/robot.toml)\n"
    "  --id N           the robot ID, 0..255 (overrides robot.id)\n"
    "  --hostname NAME  take the robot ID from NAME instead of the host name\n"
    "  --steps N        stop after N steps (overrides robot.max_steps; 0 = until a signal)\n"
    "  --check-config   read the configuration, print the robot ID and exit\n";

struct Args {
  std::string config = "/etc/tsswarm/robot.toml";
  std::string hostname;
  long long steps = -1;
  long long id = -1;
  bool check = false;
};

bool parse_args(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::cerr << "tsswarm-robot: " << name << " needs a value\n" << kUsage;
        return nullptr;
      }
      return argv[++i];
    };
    if (s == "--help" || s == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else if (s == "--config") {
      const char* v = value("--config");
      if (!v) return false;
      a.config = v;
    } else if (s == "--hostname") {
      const char* v = value("--hostname");
      if (!v) return false;
      a.hostname = v;
    } else if (s == "--steps") {
      const char* v = value("--steps");
      if (!v) return false;
      char* end = nullptr;
      a.steps = std::strtoll(v, &end, 10);
      if (end == v || *end != '\0' || a.steps < 0) {
        std::cerr << "tsswarm-robot: --steps: \"" << v << "\" is not a number >= 0\n";
        return false;
      }
    } else if (s == "--id") {
      const char* v = value("--id");
      if (!v) return false;
      char* end = nullptr;
      a.id = std::strtoll(v, &end, 10);
      if (end == v || *end != '\0' || a.id < 0 || a.id > 255) {
        std::cerr << "tsswarm-robot: --id: \"" << v << "\" is not a robot ID 0..255\n";
        return false;
      }
    } else if (s == "--check-config") {
      a.check = true;
    } else {
      std::cerr << "tsswarm-robot: unknown argument \"" << s << "\"\n" << kUsage;
      return false;
    }
  }
  return true;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

std::string ms(std::int64_t ns) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f ms", static_cast<double>(ns) / 1e6);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parse_args(argc, argv, args)) return 1;
  rr::Log log(std::cerr);

  rr::RobotConfig cfg;
  std::uint8_t id = 0;
  try {
    cfg = rr::load_config(args.config);
    if (args.steps >= 0) cfg.max_steps = static_cast<std::uint64_t>(args.steps);
    if (args.id >= 0) cfg.id = std::to_string(args.id);
    id = rr::resolve_robot_id(cfg, args.hostname.empty() ? host_name() : args.hostname);
  } catch (const rr::ConfigError& e) {
    log.error(e.what());
    return 1;
  }
  if (args.check) {
    std::cout << "config " << args.config << ": robot " << int{id} << ", controller " << cfg.controller_type
              << ", link " << (cfg.link.enabled ? cfg.link.transport + " " + cfg.link.device : "off") << ", i2c "
              << cfg.i2c_bus << ", camera " << (cfg.camera.enabled ? cfg.camera.source + " " + cfg.camera.device : "off")
              << "\n";
    return 0;
  }

  // Signals first: a SIGTERM during start-up still ends in a clean stop.
  rr::install_shutdown_handlers();
  log.info("robot " + std::to_string(id) + ", controller " + cfg.controller_type + ", config " + args.config);

  std::unique_ptr<rr::BoardRobot> board;
  try {
    board = std::make_unique<rr::BoardRobot>(cfg, id, log);
  } catch (const rr::ConfigError& e) {
    log.error(e.what());
    return 1;
  } catch (const std::exception& e) {
    log.error(std::string("cannot start the devices: ") + e.what());
    return 2;
  }

  rr::Runtime runtime(board->loop_devices(), board->raw_wheels(), log);
  std::unique_ptr<tsswarm::hal::Controller> controller;
  try {
    controller = rr::make_controller(cfg, board->devices(runtime.health(), runtime.clock()));
  } catch (const std::exception& e) {
    log.error(e.what());
    board->safe_stop();
    return 1;
  }
  runtime.set_controller(controller.get());

  rr::MonotonicClock clock;
  rr::StepLoop loop(clock, static_cast<std::int64_t>(cfg.period_ms) * 1'000'000, [&](const rr::Overrun& o) {
    log.warn("overrun: step " + std::to_string(o.step) + " took " + ms(o.step_ns) + ", ended " + ms(o.late_ns) +
             " after the next deadline; " + std::to_string(o.skipped) + " deadline(s) skipped");
  });

  int status = 0;
  rr::LoopStats stats;
  try {
    stats = loop.run(
        [&](std::uint64_t k) {
          runtime.step();
          if (cfg.log_every_steps > 0 && (k + 1) % static_cast<std::uint64_t>(cfg.log_every_steps) == 0) {
            const auto w = board->raw_wheels()->commanded_cm_s();
            char wheels[64];
            std::snprintf(wheels, sizeof wheels, "wheels %.2f %.2f cm/s", w.left_cm_s, w.right_cm_s);
            log.info("status: " + runtime.status_line() + "; " + wheels + "; overruns " +
                     std::to_string(loop.stats().overruns));
          }
        },
        [] { return rr::shutdown_requested(); }, cfg.max_steps);
  } catch (const std::exception& e) {
    status = 3;  // Runtime::step has stopped the robot and logged why
  }
  stats = loop.stats();

  controller.reset();
  board->safe_stop();
  const int sig = rr::shutdown_signal();
  log.info(std::string("stopped (") + (sig != 0 ? "signal " + std::to_string(sig) : status ? "controller failure" : "step limit") +
           ") after " + std::to_string(stats.steps) + " steps: wheels 0, LEDs off, emitters off; overruns " +
           std::to_string(stats.overruns) + " (worst " + ms(stats.worst_overrun_ns) + " late), longest step " +
           ms(stats.worst_step_ns));
  return status;
}
