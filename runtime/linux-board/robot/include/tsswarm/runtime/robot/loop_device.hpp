#pragma once
// A device as the step loop drives it. Each driver of runtime/linux-board
// keeps its own thread(s) and publishes snapshots; the composition root wraps
// it in a LoopDevice so that the loop can, once per step,
//   sense()     take the newest snapshot for this step's controller,
//   act()       hand this step's actuator commands to the device,
//   safe_stop() wheels 0, LEDs off, emitters off (shutdown, a fatal error),
// and ask whether it is degraded (no answer, garbage, stale data).
#include <string>

#include "tsswarm/hal/device_health.hpp"

namespace tsswarm::runtime::robot {

class LoopDevice {
 public:
  virtual ~LoopDevice() = default;
  virtual hal::Device id() const = 0;
  virtual void sense() = 0;
  virtual void act() = 0;
  // Must not throw; best effort (the device may be gone).
  virtual void safe_stop() noexcept = 0;
  // After sense(): true while the device's data or actuation cannot be trusted.
  virtual bool degraded() const = 0;
  // Why it is degraded / its error counters, for the log ("" = nothing to say).
  virtual std::string status() const { return {}; }
};

}  // namespace tsswarm::runtime::robot
