#pragma once
// What a Mark I robot perceives in one step, digested from the raw devices:
// decoded RAB messages with the sender's range and bearing, neighbours seen by
// the camera (LED blobs clustered into robots), and TAM LEDs. Robot frame: x
// forward, y left, cm.
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "tsswarm/controller/mark1_message.hpp"
#include "tsswarm/hal/omni_camera.hpp"
#include "tsswarm/hal/rab.hpp"

namespace tsswarm::controller::mark1 {

inline constexpr double kPi = 3.14159265358979323846;
// A RAB sender and a camera robot are the same robot if their bearings agree
// this well (RAB bearing noise is ~0.1 rad).
inline constexpr double kMatchRad = 0.45;

struct V2 {
  double x = 0, y = 0;
  V2 operator+(V2 o) const { return {x + o.x, y + o.y}; }
  V2 operator-(V2 o) const { return {x - o.x, y - o.y}; }
  V2 operator*(double k) const { return {x * k, y * k}; }
  double norm() const { return std::sqrt(x * x + y * y); }
  double angle() const { return std::atan2(y, x); }
  static V2 polar(double r, double a) { return {r * std::cos(a), r * std::sin(a)}; }
};
inline double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
inline V2 rot90_cw(V2 a) { return {a.y, -a.x}; }
inline V2 rot90_ccw(V2 a) { return {-a.y, a.x}; }
inline double wrap_pi(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// One decoded RAB message and where it came from.
struct Heard {
  Message msg;
  Sender from;
  V2 pos;          // sender position, cm: the camera's if matched
  double range_cm;
  double bearing_rad;
  // Matched with a robot of the sender's role colour seen by the camera:
  // position and range are then the camera's. The RAB range alone is far too
  // noisy (log-normal strength) to tell 10 cm from 40 cm.
  bool seen = false;
};

// A robot seen by the camera: the centroid of its LED blobs.
struct Seen {
  hal::Colour colour;
  V2 pos;
  double distance_cm;
  double angle_rad;
  int heard = -1;  // index in Perception::heard of its message this step, -1 = none
};

struct Perception {
  std::vector<Heard> heard;     // in arrival order
  std::vector<Seen> robots;     // lit robots (role colours), nearest first
  std::vector<Seen> tams;       // TAM LEDs (task colours), nearest first
  int foreign_packets = 0;      // payloads that are not messages of `layout`
  Layout layout = Layout::mark1;  // the variant's message layout

  // Clears and refills from this step's readings.
  void update(std::span<const hal::RabPacket> packets, std::span<const hal::Blob> blobs);

  // The nearest camera robot of `colour` within `tolerance_cm` of `pos`.
  const Seen* seen_near(V2 pos, hal::Colour colour, double tolerance_cm) const;
  // Chain members (cyan, yellow, magenta robots) seen by the camera.
  static bool is_chain_colour(hal::Colour c) {
    return c == hal::Colour::cyan || c == hal::Colour::yellow || c == hal::Colour::magenta;
  }
};

}  // namespace tsswarm::controller::mark1
