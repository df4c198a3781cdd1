#pragma once
// One robot's sense -> control -> act step over its LoopDevices (the loop
// paces it, step_loop.hpp). In step():
//   1. sense: every device takes its newest snapshot; a device that throws
//      or reports degraded() is marked in the HealthBoard (transitions are
//      logged with the device's status); when the dsPIC link becomes
//      degraded the raw wheels are stopped at once;
//   2. control: the controller's step(), single-threaded, reading only the
//      snapshots (through the guards, guards.hpp);
//   3. act: every device applies this step's commands;
//   then the step clock advances.
// safe_stop() stops every device (wheels 0, LEDs off, emitters off).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tsswarm/hal/robot_devices.hpp"
#include "tsswarm/hal/step_clock.hpp"
#include "tsswarm/runtime/robot/health_board.hpp"
#include "tsswarm/runtime/robot/log.hpp"
#include "tsswarm/runtime/robot/loop_device.hpp"

namespace tsswarm::runtime::robot {

class RobotStepClock final : public hal::StepClock {
 public:
  std::uint64_t step() const override { return steps_; }
  void advance() { ++steps_; }

 private:
  std::uint64_t steps_ = 0;
};

class Runtime {
 public:
  // `raw_wheels` (may be null) is the wheels driver itself, not the guard.
  Runtime(std::vector<LoopDevice*> devices, hal::Wheels* raw_wheels, Log& log);

  void set_controller(hal::Controller* c) { controller_ = c; }
  // One step. Exceptions of the controller propagate (after safe_stop()).
  void step();
  void safe_stop() noexcept;

  const HealthBoard& health() const { return health_; }
  const hal::StepClock& clock() const { return clock_; }
  // Steps during which device d was degraded.
  std::uint64_t degraded_steps(hal::Device d) const { return degraded_steps_[static_cast<std::size_t>(d)]; }
  // "link ok, rab ok, camera DEGRADED (...)".
  std::string status_line() const;

 private:
  std::vector<LoopDevice*> devices_;
  hal::Wheels* raw_wheels_;
  Log& log_;
  hal::Controller* controller_ = nullptr;
  HealthBoard health_;
  RobotStepClock clock_;
  std::array<std::uint64_t, hal::kDeviceCount> degraded_steps_{};
};

}  // namespace tsswarm::runtime::robot
