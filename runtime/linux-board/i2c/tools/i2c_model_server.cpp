// tsswarm-i2c-model-server: serves the emulated I2C devices of one robot (the
// range-and-bearing board running the real firmware logic, the ground sensor,
// the RGB LEDs) on a UNIX socket; the robot uses the bus "unix:PATH".
// docs/runtime/i2c.md.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>

#include "tsswarm/runtime/i2c/model_bench.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

int usage(const char* msg) {
  if (msg != nullptr) std::cerr << "tsswarm-i2c-model-server: " << msg << "\n";
  std::cerr << "usage: tsswarm-i2c-model-server --socket PATH [--neighbour ID,BEARING_DEG,RANGE_CM]\n"
               "                                 [--ground L,C,R] [--ready-file PATH]\n"
               "  --neighbour  the board receives a message {ID,0,0,0} every 100 ms from that bearing/range\n"
               "  --ground     raw ground sensor values (default 800,800,800)\n"
               "  --ready-file written once the socket listens (for scripts)\n";
  return 2;
}

bool parse_list(const std::string& s, double* out, int n) {
  std::istringstream in(s);
  std::string item;
  int i = 0;
  while (std::getline(in, item, ',')) {
    if (i >= n) return false;
    char* end = nullptr;
    out[i] = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') return false;
    ++i;
  }
  return i == n;
}
}  // namespace

int main(int argc, char** argv) {
  using namespace tsswarm::runtime::i2c;
  ModelBenchConfig cfg;
  std::string ready;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(("missing value after " + a).c_str());
    const std::string v = argv[++i];
    if (a == "--socket") {
      cfg.socket_path = v;
    } else if (a == "--neighbour") {
      double x[3];
      if (!parse_list(v, x, 3) || x[0] < 0 || x[0] > 255 || !(x[2] > 0)) return usage("bad --neighbour");
      BenchNeighbour n;
      n.payload = {static_cast<std::uint8_t>(x[0]), 0, 0, 0};
      n.bearing_rad = x[1] * std::numbers::pi / 180.0;
      n.range_cm = x[2];
      cfg.neighbour = n;
    } else if (a == "--ground") {
      double x[3];
      if (!parse_list(v, x, 3)) return usage("bad --ground");
      for (int c = 0; c < 3; ++c) {
        if (x[c] < 0 || x[c] > 65535) return usage("bad --ground");
        cfg.ground_raw[static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(x[c]);
      }
    } else if (a == "--ready-file") {
      ready = v;
    } else {
      return usage(("unknown option " + a).c_str());
    }
  }
  if (cfg.socket_path.empty()) return usage("--socket is required");
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    ModelBench bench(cfg);
    bench.start();
    std::cout << "tsswarm-i2c-model-server: listening on " << cfg.socket_path << " (bus \"unix:" << cfg.socket_path
              << "\"): rab 0x20, ground 0x60, rgb leds 0x61" << std::endl;
    if (!ready.empty()) {
      if (std::FILE* f = std::fopen(ready.c_str(), "w")) {
        std::fputs("ready\n", f);
        std::fclose(f);
      }
    }
    while (g_stop == 0) {
      struct timespec ts{0, 50 * 1000 * 1000};
      nanosleep(&ts, nullptr);
    }
    bench.stop();
    const auto leds = bench.leds().leds();
    std::cout << "tsswarm-i2c-model-server: stopped; " << bench.bus().transfers() << " transfers, "
              << bench.frames_emitted() << " frames emitted, last data 0x" << std::hex << bench.last_emitted_data()
              << std::dec << ", LED0 rgb " << int(leds[0][0]) << "," << int(leds[0][1]) << "," << int(leds[0][2])
              << ", board tx busy " << bench.rab().tx_busy() << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-i2c-model-server: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
