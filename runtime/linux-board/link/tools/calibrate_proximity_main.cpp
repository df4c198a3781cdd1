// tsswarm-calibrate-proximity: measures the 8 proximity sensors with no
// obstacle and at contact through the dsPIC link and writes the calibration
// file that LinkProximity reads (docs/runtime/link.md).
//
//   tsswarm-calibrate-proximity --device /dev/ttyS0 --out prox.toml
//       [--baud 115200] [--samples 20] [--period-ms 100]
//       [--expect-build-id 0x12345678]
//   tsswarm-calibrate-proximity --can can0 --robot-id 3 --out prox.toml
//
// Exit status: 0 written, 1 calibration or link error, 2 usage error.
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "tsswarm/lb/link/calibrate_proximity.hpp"
#include "tsswarm/lb/link/can_socket.hpp"
#include "tsswarm/lb/link/serial_port.hpp"

namespace {

int usage(const std::string& why) {
  std::cerr << "tsswarm-calibrate-proximity: " << why
            << "\nusage: tsswarm-calibrate-proximity (--device PATH [--baud N] | --can IFACE --robot-id N)"
               " --out FILE [--samples N] [--period-ms N] [--expect-build-id HEX]\n";
  return 2;
}

// True once a whole line has arrived on stdin (never blocks).
bool stdin_line_ready(std::string& pending) {
  for (;;) {
    const auto nl = pending.find('\n');
    if (nl != std::string::npos) {
      pending.erase(0, nl + 1);
      return true;
    }
    pollfd pf{0, POLLIN, 0};
    if (::poll(&pf, 1, 0) <= 0) return false;
    char buf[256];
    const ssize_t r = ::read(0, buf, sizeof buf);
    if (r <= 0) throw std::runtime_error("standard input closed before the operator confirmed the step");
    pending.append(buf, static_cast<std::size_t>(r));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string device, can_if, out;
  int baud = 115200, robot_id = -1, samples = 20, period = 100;
  long long expect = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--device") device = value();
      else if (a == "--can") can_if = value();
      else if (a == "--robot-id") robot_id = std::stoi(value());
      else if (a == "--out") out = value();
      else if (a == "--baud") baud = std::stoi(value());
      else if (a == "--samples") samples = std::stoi(value());
      else if (a == "--period-ms") period = std::stoi(value());
      else if (a == "--expect-build-id") expect = std::stoll(value(), nullptr, 16);
      else if (a == "--help" || a == "-h") {
        usage("help");
        return 0;
      }
      else return usage("unknown option " + a);
    } catch (const std::exception& e) {
      return usage(a + ": " + e.what());
    }
  }
  if (out.empty()) return usage("--out is required");
  if (device.empty() == can_if.empty()) return usage("give exactly one of --device and --can");
  if (!can_if.empty() && (robot_id < 0 || robot_id > 127)) return usage("--can needs --robot-id 0..127");
  if (samples < 1 || period < 10 || period > 1000) return usage("--samples >= 1, --period-ms 10..1000");
  try {
    std::unique_ptr<tsswarm::lb::ByteTransport> transport;
    std::unique_ptr<tsswarm::lb::CanSocket> can;
    if (!device.empty()) {
      transport = std::make_unique<tsswarm::lb::SerialPort>(tsswarm::lb::SerialConfig{device, baud, 200});
    } else {
      can = std::make_unique<tsswarm::lb::CanSocket>(can_if, static_cast<int>(EPL_CAN_ID_TO_HOST) + robot_id);
      transport = std::make_unique<tsswarm::lb::CanLinkTransport>(*can, static_cast<std::uint8_t>(robot_id));
    }
    tsswarm::lb::LinkClientConfig lc;
    lc.period_ms = static_cast<std::uint16_t>(period);
    lc.listen_steps = 0;  // measure proximity every period
    if (expect >= 0) lc.expected_firmware_build_id = static_cast<std::uint32_t>(expect);
    tsswarm::lb::EpuckLinkClient link(*transport, lc);
    std::cout << "Connecting to the dsPIC on " << transport->name() << " ..." << std::endl;
    link.connect();
    std::cout << "Connected: firmware build id 0x" << std::hex << link.firmware_build_id() << std::dec << std::endl;
    tsswarm::lb::ProximityCalibrationRun run;
    run.samples = samples;
    run.wait_ms = 3 * period;
    std::string pending;
    tsswarm::lb::CalibrationOperator op{
        [](const std::string& s) { std::cout << s << std::endl; },
        [&](int) { return stdin_line_ready(pending); }};
    tsswarm::lb::ProximityCalibration cal;
    try {
      cal = tsswarm::lb::calibrate_proximity(link, run, op);
    } catch (...) {
      (void)link.shutdown();  // STOP: the firmware does not sit in watchdog fault
      throw;
    }
    (void)link.shutdown();
    tsswarm::lb::save_proximity_calibration(cal, out);
    std::cout << "Wrote " << out << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-calibrate-proximity: " << e.what() << std::endl;
    return 1;
  }
}
