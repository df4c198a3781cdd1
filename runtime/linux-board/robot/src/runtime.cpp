#include "tsswarm/runtime/robot/runtime.hpp"

#include <exception>
#include <utility>

namespace tsswarm::runtime::robot {

Runtime::Runtime(std::vector<LoopDevice*> devices, hal::Wheels* raw_wheels, Log& log)
    : devices_(std::move(devices)), raw_wheels_(raw_wheels), log_(log) {}

void Runtime::step() {
  log_.set_step(clock_.step());
  // Sense.
  for (LoopDevice* d : devices_) {
    bool bad = false;
    std::string why;
    try {
      d->sense();
      bad = d->degraded();
      if (bad) why = d->status();
    } catch (const std::exception& e) {
      bad = true;
      why = e.what();
    }
    const auto name = std::string(hal::device_name(d->id()));
    if (health_.set(d->id(), bad)) {
      if (bad)
        log_.warn(name + " degraded" + (why.empty() ? "" : ": " + why));
      else
        log_.info(name + " recovered" + (d->status().empty() ? "" : " (" + d->status() + ")"));
      if (bad && d->id() == hal::Device::dspic_link && raw_wheels_ != nullptr) {
        raw_wheels_->set_speed_cm_s(0.0, 0.0);
        log_.warn("wheels held at 0 while the dsPIC link is degraded");
      }
    }
    if (bad) ++degraded_steps_[static_cast<std::size_t>(d->id())];
  }
  // Control.
  if (controller_ != nullptr) {
    try {
      controller_->step();
    } catch (const std::exception& e) {
      log_.error(std::string("controller failed: ") + e.what() + "; stopping the robot");
      safe_stop();
      throw;
    }
  }
  // Act.
  for (LoopDevice* d : devices_) {
    try {
      d->act();
    } catch (const std::exception& e) {
      if (health_.set(d->id(), true)) log_.warn(std::string(hal::device_name(d->id())) + " degraded: " + e.what());
    }
  }
  clock_.advance();
}

void Runtime::safe_stop() noexcept {
  if (raw_wheels_ != nullptr) {
    try {
      raw_wheels_->set_speed_cm_s(0.0, 0.0);
    } catch (...) {
    }
  }
  for (LoopDevice* d : devices_) d->safe_stop();
}

std::string Runtime::status_line() const {
  std::string s;
  for (const LoopDevice* d : devices_) {
    if (!s.empty()) s += ", ";
    s += std::string(hal::device_name(d->id()));
    s += health_.degraded(d->id()) ? " DEGRADED" : " ok";
    const auto st = d->status();
    if (!st.empty()) s += " (" + st + ")";
  }
  return s;
}

}  // namespace tsswarm::runtime::robot
