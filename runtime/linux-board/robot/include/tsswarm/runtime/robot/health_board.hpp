#pragma once
// hal::DeviceHealth as the step loop fills it: one flag per device, set in
// the sense phase from the devices' degraded() and stable for the rest of the
// step. A device that is not fitted (disabled in the configuration) is never
// degraded.
#include <array>

#include "tsswarm/hal/device_health.hpp"

namespace tsswarm::runtime::robot {

class HealthBoard final : public hal::DeviceHealth {
 public:
  bool degraded(hal::Device d) const override { return flags_[static_cast<std::size_t>(d)]; }
  // Returns true when the flag changed.
  bool set(hal::Device d, bool degraded) {
    auto& f = flags_[static_cast<std::size_t>(d)];
    const bool changed = f != degraded;
    f = degraded;
    return changed;
  }

 private:
  std::array<bool, hal::kDeviceCount> flags_{};
};

}  // namespace tsswarm::runtime::robot
