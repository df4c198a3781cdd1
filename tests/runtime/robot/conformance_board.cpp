// BoardBackend: the conformance situations staged on the linux-board
// drivers and their fake buses.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "conformance_backends.hpp"
#include "link_test_util.hpp"  // tests/runtime/link: PicPeer on a pty + client
#include "rab_rig.hpp"        // tests/runtime/i2c: RabDriver on the board model
#include "render.hpp"         // tests/runtime/camera: frames from the camera model
#include "tsswarm/lb/link/link_hal.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/i2c/device_models.hpp"
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"
#include "tsswarm/runtime/i2c/rgb_led_driver.hpp"

namespace tsswarm::conformance {

namespace i2c = tsswarm::runtime::i2c;
namespace cam = tsswarm::runtime::camera;

namespace {

constexpr std::uint16_t kNoObstacle = 100;  // ADC counts, the calibration's two levels
constexpr std::uint16_t kContact = 3000;

lb::ProximityCalibration test_calibration() {
  lb::ProximityCalibration c;
  c.no_obstacle.fill(kNoObstacle);
  c.contact.fill(kContact);
  c.samples = 1;
  return c;
}

}  // namespace

struct BoardBackend::Link {
  lb::test::PtyLink pty;
  lb::LinkProximity proximity{pty.client, test_calibration()};
  lb::LinkWheels wheels{pty.client};
  Link() { pty.client.connect(); }
  // Steps until the client's newest proximity equals `want` (bounded).
  void show(const std::array<std::uint16_t, EPL_PROX_COUNT>& want) {
    pty.peer.set_reflected(want);
    if (!pty.step_until([&] { return pty.client.prox_known() && pty.client.reflected() == want; }, 40))
      throw std::runtime_error("the firmware peer never reported the staged proximity");
  }
};

BoardBackend::BoardBackend() = default;
BoardBackend::~BoardBackend() = default;

BoardBackend::Link& BoardBackend::link() {
  if (!link_) link_ = std::make_unique<Link>();
  return *link_;
}

std::vector<hal::RabPacket> BoardBackend::rab_from(double range_cm, double bearing_rad, const hal::RabPayload& p) {
  rig::RabRig r;
  r.start();
  // What the board measures for a sender at (range, bearing): the bearing as
  // int16 = trunc(rad * 1e4), the raw range by inverting k * e^(a + b raw).
  const double raw = (std::log(range_cm / i2c::kRabDefaultK) - i2c::kRabRangeA) / i2c::kRabRangeB;
  r.board.deliver(i2c::RabDriver::word_from_payload(p), static_cast<std::int16_t>(std::trunc(bearing_rad * 1e4)),
                  static_cast<std::uint16_t>(std::lround(raw)));
  r.poll_tick();
  r.drv->sense();
  const auto pk = r.drv->packets();
  return {pk.begin(), pk.end()};
}

bool BoardBackend::send_on_reaches(int emitter, double bearing_rad) {
  rig::RabRig r;
  r.start();
  const hal::RabPayload p{42, 0, 0, 0};
  r.drv->send_on(emitter, p);
  r.drv->act();
  r.emit_tick();
  // The emitter mounted over the bearing's sector must carry the frame.
  const int want = hal::rab_emitter_for_bearing(bearing_rad);
  for (const auto& f : r.air())
    if (f.data == i2c::RabDriver::word_from_payload(p) && (f.emitters & (1u << want)) != 0) return true;
  return false;
}

Readings BoardBackend::proximity_contact(int sensor) {
  std::array<std::uint16_t, EPL_PROX_COUNT> v{};
  v.fill(kNoObstacle);
  v[static_cast<std::size_t>(sensor)] = kContact;
  link().show(v);
  return link().proximity.read();
}

Readings BoardBackend::proximity_clear() {
  std::array<std::uint16_t, EPL_PROX_COUNT> v{};
  v.fill(kNoObstacle);
  link().show(v);
  return link().proximity.read();
}

std::vector<hal::Blob> BoardBackend::blobs_of(hal::Colour c, double distance_cm, double angle_rad) {
  const cam::CameraCalibration cal = cam::default_calibration();
  hal::RandomStream rng(11);
  cam::RgbFrame f = cam::testing::floor_frame(cal, rng);
  const std::vector<hal::Blob> scene = {{c, distance_cm, angle_rad}};
  cam::testing::render_blobs(f, cal, scene, rng);
  cam::BlobDetector d(cal);
  std::vector<hal::Blob> out;
  d.detect(f, out);
  return out;
}

hal::Wheels::Speeds BoardBackend::wheels(double l, double r) {
  link().wheels.set_speed_cm_s(l, r);
  return link().wheels.commanded_cm_s();
}

hal::Wheels::Speeds BoardBackend::applied_wheels(double l, double r) {
  auto& k = link();
  k.wheels.set_speed_cm_s(l, r);
  const auto want_l = lb::wheel_cm_s_to_steps_s(l), want_r = lb::wheel_cm_s_to_steps_s(r);
  k.pty.client.act();
  if (!k.pty.peer.wait_until([&](const lb::test::PicPeerState& s) { return s.out.left_sps == want_l && s.out.right_sps == want_r; },
                             lb::test::kPeerTimeoutMs))
    throw std::runtime_error("the firmware peer never applied the wheel command");
  const auto s = k.pty.peer.state();
  return {lb::wheel_steps_s_to_cm_s(s.out.left_sps), lb::wheel_steps_s_to_cm_s(s.out.right_sps)};
}

std::array<double, 3> BoardBackend::ground(double reflectance) {
  i2c::FakeI2cBus bus;
  i2c::GroundSensorModel model;
  bus.attach(i2c::kGroundSensorAddress, model);
  i2c::GroundCalibration cal;
  cal.black = {120, 140, 110};
  cal.white = {900, 950, 880};
  i2c::GroundSensorDriver d(bus, cal);
  std::array<std::uint16_t, 3> raw{};
  for (std::size_t i = 0; i < 3; ++i)
    raw[i] = static_cast<std::uint16_t>(std::lround(cal.black[i] + reflectance * (cal.white[i] - cal.black[i])));
  model.set_raw(raw);
  if (!d.sample().ok()) throw std::runtime_error("ground sample failed: " + d.last_error());
  return d.read();
}

hal::Colour BoardBackend::rgb_after(hal::Colour c) {
  i2c::FakeI2cBus bus;
  i2c::RgbLedModel model;
  bus.attach(i2c::kRgbLedAddress, model);
  i2c::RgbLedDriver d(bus);
  d.set_all(c);
  if (!d.apply().ok()) throw std::runtime_error("LED write failed: " + d.last_error());
  // What the three LEDs are driven with must be the colour's nominal values.
  const hal::Rgb8 want = hal::colour_rgb(c);
  for (const auto& led : model.leds())
    if (led[0] != want.r || led[1] != want.g || led[2] != want.b) return hal::Colour::white;
  return d.current();
}

}  // namespace tsswarm::conformance
