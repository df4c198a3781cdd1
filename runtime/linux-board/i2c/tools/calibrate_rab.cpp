// tsswarm-calibrate-rab: measures the range-and-bearing factor k with two
// robots 20 cm apart and writes the calibration file (docs/runtime/i2c.md).
#include <ctime>
#include <iostream>
#include <string>

#include "tsswarm/runtime/i2c/calibration.hpp"
#include "tsswarm/runtime/i2c/open_bus.hpp"

int main(int argc, char** argv) {
  using namespace tsswarm::runtime::i2c;
  std::string bus_spec, out_path;
  RabCalibrationOptions opt;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--bus") bus_spec = v;
    else if (a == "--out") out_path = v;
    else if (a == "--distance-cm") opt.distance_cm = std::stod(v);
    else if (a == "--messages") opt.messages = std::stoi(v);
    else {
      std::cerr << "tsswarm-calibrate-rab: unknown option " << a << "\n";
      return 2;
    }
  }
  if (bus_spec.empty() || out_path.empty() || argc % 2 == 0) {
    std::cerr << "usage: tsswarm-calibrate-rab --bus /dev/i2c-3|unix:PATH --out rab-calibration.toml\n"
                 "                             [--distance-cm 20] [--messages 100]\n";
    return 2;
  }
  try {
    auto bus = open_i2c_bus(bus_spec);
    RabDriverConfig cfg;
    RabDriver rab(*bus, cfg);
    if (I2cResult r = rab.start(); !r)
      std::cerr << "warning: range-and-bearing board not answering yet: " << r.message() << "\n";
    const RabCalibrationResult res = calibrate_rab(rab, opt, std::cout, [] {
      struct timespec ts{0, 100 * 1000 * 1000};
      nanosleep(&ts, nullptr);
    });
    rab.stop();
    RabCalibration c{res.k};
    write_text_file(out_path, format_rab_calibration(c, "range-and-bearing calibration (tsswarm-calibrate-rab)\n"
                                                        "range_cm = k * exp(a + b * raw); mean raw " +
                                                            std::to_string(res.mean_raw) + " over " +
                                                            std::to_string(res.messages) + " messages at " +
                                                            std::to_string(opt.distance_cm) + " cm"));
    std::cout << "5. Wrote " << out_path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-calibrate-rab: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
