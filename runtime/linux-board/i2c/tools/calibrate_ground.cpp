// tsswarm-calibrate-ground: black / white calibration of the ground sensor;
// writes the calibration file (docs/runtime/i2c.md).
#include <ctime>
#include <iostream>
#include <string>

#include "tsswarm/runtime/i2c/calibration.hpp"
#include "tsswarm/runtime/i2c/open_bus.hpp"

int main(int argc, char** argv) {
  using namespace tsswarm::runtime::i2c;
  std::string bus_spec, out_path;
  GroundCalibrationOptions opt;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--bus") bus_spec = v;
    else if (a == "--out") out_path = v;
    else if (a == "--samples") opt.samples = std::stoi(v);
    else {
      std::cerr << "tsswarm-calibrate-ground: unknown option " << a << "\n";
      return 2;
    }
  }
  if (bus_spec.empty() || out_path.empty() || argc % 2 == 0) {
    std::cerr << "usage: tsswarm-calibrate-ground --bus /dev/i2c-3|unix:PATH --out ground-calibration.toml "
                 "[--samples 20]\n";
    return 2;
  }
  try {
    auto bus = open_i2c_bus(bus_spec);
    GroundSensorDriver ground(*bus, GroundCalibration{});
    const GroundCalibration cal = calibrate_ground(ground, opt, std::cin, std::cout, [] {
      struct timespec ts{0, 20 * 1000 * 1000};
      nanosleep(&ts, nullptr);
    });
    write_text_file(out_path, format_ground_calibration(cal, "ground sensor calibration (tsswarm-calibrate-ground)\n"
                                                              "raw counts on black and white, left/centre/right"));
    std::cout << "3. Wrote " << out_path << "\n";
  } catch (const std::exception& e) {
    std::cerr << "tsswarm-calibrate-ground: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
