#pragma once
// The robot runtime's configuration file (TOML, docs/runtime/robot.md): the
// robot's ID, the controller and its parameters, the device paths and bus
// numbers, the calibration files. Every key has a default; an unknown key, a
// wrong type or a value out of range is a ConfigError naming the file and the
// key. The controller keys are the experiment file's ([controller] for the
// random walk, [mark1] for Mark I), so a simulated experiment's tuning can be
// copied to the robots unchanged.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "tsswarm/controller/mark1_params.hpp"
#include "tsswarm/controller/random_walk.hpp"

namespace tsswarm::runtime::robot {

class ConfigError : public std::runtime_error {
 public:
  // what() = "FILE: KEY: MESSAGE" (FILE:LINE:COLUMN where the key is known).
  ConfigError(const std::string& origin, const std::string& key, const std::string& message);
  const std::string& origin() const { return origin_; }
  const std::string& key() const { return key_; }

 private:
  std::string origin_, key_;
};

struct I2cDeviceConfig {
  bool enabled = true;
  std::string bus;         // bus spec for this device; "" = [i2c] bus
  int address = 0;         // 7-bit address
  std::string calibration; // calibration file ("" = built-in defaults)
};

struct LinkConfig {
  bool enabled = true;
  std::string transport = "serial";  // "serial" (UART2, termios) or "can" (SocketCAN)
  std::string device = "/dev/ttyS0"; // serial device or pty; for CAN the interface name ("can0")
  int baud = 115200;
  int timeout_ms = 30;               // one exchange's reply timeout
  std::string proximity_calibration; // "" = built-in defaults
};

struct CameraConfig {
  bool enabled = true;
  std::string source = "v4l2";        // "v4l2" (device), "files" (a folder of frames, tests) or
                                      // "opencv" (OpenCV videoio; host builds only)
  std::string device = "/dev/video1"; // V4L2 device, the frames folder for "files", or for "opencv"
                                      // a device, a video file or an image sequence pattern
  std::string calibration;            // blob-detector calibration ("" = built-in defaults)
};

struct RobotConfig {
  std::string file;  // the file it was read from ("" = defaults only)

  // [robot]
  std::string id = "hostname";  // "hostname", "file" (read id_file) or a number 0..255
  std::string id_file = "/etc/tsswarm/robot-id";
  std::uint64_t seed = 1;       // the controller's random stream: derive_seed(seed, robot id)
  int period_ms = 100;          // control period; 100 on the robot (hal::kControlPeriodS)
  std::uint64_t max_steps = 0;  // stop after this many steps (0 = until SIGINT/SIGTERM)
  int log_every_steps = 100;    // a status line every N steps (0 = never)

  // [controller]
  std::string controller_type = "mark1";  // "mark1" or "random_walk"
  int tasks = 3;                          // Mark I: m, the number of TAMs to sequence
  controller::RandomWalkParams walk;      // [controller] keys of the random walk
  controller::Mark1Params mark1;          // [mark1] keys

  // Devices. A bus spec is "/dev/i2c-N" (any path), "N" (a bus number) or
  // "unix:PATH" (the I2C socket server of runtime/linux-board/i2c).
  std::string i2c_bus = "/dev/i2c-3";  // [i2c] bus: the Overo's expansion bus
  I2cDeviceConfig rab{true, "", 0x20, ""};
  I2cDeviceConfig ground{true, "", 0x60, ""};
  I2cDeviceConfig rgb_leds{true, "", 0x61, ""};
  int rab_tx_power = 100;       // [rab] tx_power: 0 = longest range .. 255 = shortest (board default 100)
  LinkConfig link;
  CameraConfig camera;
};

// The bus spec a device is opened on: its own `bus`, else [i2c] bus.
std::string bus_spec(const RobotConfig& cfg, const I2cDeviceConfig& d);
// Whether this build has the OpenCV videoio camera source (camera.source =
// "opencv"): host builds with OpenCV videoio; never the armhf (overo) build.
bool opencv_camera_available();

// Reads `path`. Throws ConfigError (file, key, message) on any error,
// including a file that cannot be read or is not valid TOML.
RobotConfig load_config(const std::string& path);
// The same from text; `name` is used as the file name in errors.
RobotConfig parse_config(const std::string& text, const std::string& name);

// The robot's one-byte ID as configured: a number, the trailing number of
// `hostname` ("epuck-07" -> 7), or the number in id_file. Throws ConfigError
// (key robot.id) when there is no number or it is outside 0..255.
std::uint8_t resolve_robot_id(const RobotConfig& cfg, const std::string& hostname);
// The trailing decimal number of a host name, if any ("epuck12" -> 12).
std::optional<long> trailing_number(const std::string& text);

}  // namespace tsswarm::runtime::robot
