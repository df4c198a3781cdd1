#pragma once
// Which of a robot's devices are degraded right now: a device that did not
// answer, returned garbage, or whose data is stale. The step loop of a
// back-end updates it in its sense phase; a controller (or the back-end's own
// actuator guards) may query it. The simulator's devices are never degraded.
#include <cstdint>
#include <string_view>

namespace tsswarm::hal {

enum class Device : std::uint8_t {
  dspic_link = 0,  // the base: wheels, proximity, ring LEDs, TAM IR link
  rab,             // range-and-bearing board
  ground,          // ground sensor board
  rgb_leds,        // the omnivision module's RGB LEDs
  camera,          // the omnidirectional camera
};

inline constexpr int kDeviceCount = 5;

constexpr std::string_view device_name(Device d) {
  switch (d) {
    case Device::dspic_link: return "dspic_link";
    case Device::rab: return "rab";
    case Device::ground: return "ground";
    case Device::rgb_leds: return "rgb_leds";
    case Device::camera: return "camera";
  }
  return "?";
}

class DeviceHealth {
 public:
  virtual ~DeviceHealth() = default;
  // True while `d` is degraded: its readings are empty / neutral and its
  // actuation may not reach the device. Stable for the whole of one step.
  virtual bool degraded(Device d) const = 0;
  bool any_degraded() const {
    for (int i = 0; i < kDeviceCount; ++i)
      if (degraded(static_cast<Device>(i))) return true;
    return false;
  }
};

}  // namespace tsswarm::hal
