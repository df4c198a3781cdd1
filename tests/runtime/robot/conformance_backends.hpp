#pragma once
// The two back-ends of the HAL conformance suite, each able to stage the same
// physical situations: a neighbour at a range and bearing sending a RAB
// message, an obstacle touching one proximity sensor, a lit LED at a
// distance and angle, a floor of a reflectance, wheel and LED commands.
//   SimBackend:   sim-hal's devices in a two-robot World with ideal sensors.
//   BoardBackend: the linux-board drivers on their fake buses: RabDriver on
//                 the RAB board model (real firmware/rab logic), the dsPIC
//                 link client + hal adapters against the real firmware/pic
//                 logic behind a pty (PicPeer), GroundSensorDriver and
//                 RgbLedDriver on their register models, the BlobDetector on
//                 a frame rendered with the camera model of platform.md.
#include <array>
#include <memory>
#include <vector>

#include "tsswarm/hal/colour.hpp"
#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/hal/proximity_sensors.hpp"
#include "tsswarm/hal/rab.hpp"
#include "tsswarm/hal/wheels.hpp"

namespace tsswarm::conformance {

using Readings = std::array<hal::ProximityReading, hal::kProximityCount>;

class SimBackend {
 public:
  static constexpr const char* kName = "sim_hal";
  std::vector<hal::RabPacket> rab_from(double range_cm, double bearing_rad, const hal::RabPayload& p);
  bool send_on_reaches(int emitter, double bearing_rad);
  Readings proximity_contact(int sensor);
  Readings proximity_clear();
  std::vector<hal::Blob> blobs_of(hal::Colour c, double distance_cm, double angle_rad);
  hal::Wheels::Speeds wheels(double l, double r);
  hal::Wheels::Speeds applied_wheels(double l, double r);
  std::array<double, 3> ground(double reflectance);
  hal::Colour rgb_after(hal::Colour c);
};

class BoardBackend {
 public:
  static constexpr const char* kName = "linux_board";
  BoardBackend();
  ~BoardBackend();
  std::vector<hal::RabPacket> rab_from(double range_cm, double bearing_rad, const hal::RabPayload& p);
  bool send_on_reaches(int emitter, double bearing_rad);
  Readings proximity_contact(int sensor);
  Readings proximity_clear();
  std::vector<hal::Blob> blobs_of(hal::Colour c, double distance_cm, double angle_rad);
  hal::Wheels::Speeds wheels(double l, double r);
  hal::Wheels::Speeds applied_wheels(double l, double r);
  std::array<double, 3> ground(double reflectance);
  hal::Colour rgb_after(hal::Colour c);

  struct Link;  // the firmware peer + client + adapters, built on first use

 private:
  Link& link();
  std::unique_ptr<Link> link_;
};

}  // namespace tsswarm::conformance
