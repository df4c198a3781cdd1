#pragma once
// The composition of one real robot from its configuration: the one place
// that opens the buses (I2C by bus spec, the dsPIC link's serial line or CAN
// socket, the camera source), gives every driver its bus, wraps the drivers
// as LoopDevices for the step loop, puts the guards (guards.hpp) in front of
// them and hands out the hal::RobotDevices aggregate for the controller.
// A device switched off in the configuration ([rab] enabled = false, ...) is
// replaced by an inert stand-in: no readings, commands accepted and dropped.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tsswarm/hal/random_stream.hpp"
#include "tsswarm/hal/robot_devices.hpp"
#include "tsswarm/runtime/robot/config.hpp"
#include "tsswarm/runtime/robot/log.hpp"
#include "tsswarm/runtime/robot/loop_device.hpp"

namespace tsswarm::runtime::robot {

class BoardRobot {
 public:
  // Opens everything and starts the device threads. Throws
  // std::runtime_error (ConfigError for a bad calibration file) naming the
  // device or file when something cannot be opened at all; a device that is
  // there but does not answer yet is not an error (it starts degraded).
  BoardRobot(const RobotConfig& cfg, std::uint8_t robot_id, Log& log);
  ~BoardRobot();  // safe_stop() and joins the device threads
  BoardRobot(const BoardRobot&) = delete;
  BoardRobot& operator=(const BoardRobot&) = delete;

  // The devices the loop drives, in sense order (link first: its wait for the
  // dsPIC's SENSOR frame paces the rest of the sense phase).
  std::vector<LoopDevice*> loop_devices();
  // The wheels driver itself (the runtime stops it when the link degrades).
  hal::Wheels* raw_wheels();
  // The aggregate for the controller (through the guards). `health` and
  // `clock` belong to the Runtime.
  hal::RobotDevices devices(const hal::DeviceHealth& health, const hal::StepClock& clock);

  // Stops every device: wheels 0, LEDs off, emitters off, STOP to the dsPIC.
  void safe_stop() noexcept;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsswarm::runtime::robot
