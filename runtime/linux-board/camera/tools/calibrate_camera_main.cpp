// tsswarm-calibrate-camera: colour thresholds from captured frames
// (docs/runtime/camera.md; the logic is calibrate_camera_main in the library).
#include <iostream>
#include <string>
#include <vector>

#include "tsswarm/runtime/camera/calibrate.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return tsswarm::runtime::camera::calibrate_camera_main(args, std::cout, std::cerr);
}
