// The real robot's devices, composed from the configuration.
#include "tsswarm/runtime/robot/board_robot.hpp"

#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "tsswarm/lb/link/can_socket.hpp"
#include "tsswarm/lb/link/epuck_link_client.hpp"
#include "tsswarm/lb/link/link_error.hpp"
#include "tsswarm/lb/link/link_hal.hpp"
#include "tsswarm/lb/link/proximity_calibration.hpp"
#include "tsswarm/lb/link/serial_port.hpp"
#include "tsswarm/runtime/camera/board_camera.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"
#if defined(TSSWARM_CAMERA_HAVE_OPENCV) && TSSWARM_CAMERA_HAVE_OPENCV
#include "tsswarm/runtime/camera/opencv_source.hpp"
#endif
#include "tsswarm/runtime/camera/v4l2_source.hpp"
#include "tsswarm/runtime/i2c/calibration_file.hpp"
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"
#include "tsswarm/runtime/i2c/open_bus.hpp"
#include "tsswarm/runtime/i2c/rab_driver.hpp"
#include "tsswarm/runtime/i2c/rgb_led_driver.hpp"
#include "tsswarm/runtime/robot/guards.hpp"
#include "tsswarm/runtime/robot/null_devices.hpp"

namespace tsswarm::runtime::robot {

namespace {

namespace i2c = tsswarm::runtime::i2c;
namespace cam = tsswarm::runtime::camera;

std::string cfg_file(const RobotConfig& cfg) { return cfg.file.empty() ? "(defaults)" : cfg.file; }

// ---- the dsPIC link: proximity, wheels, ring LEDs, TAM link ----
class LinkLoopDevice final : public LoopDevice {
 public:
  LinkLoopDevice(lb::EpuckLinkClient& c, int wait_ms) : c_(c), wait_ms_(wait_ms) {}
  hal::Device id() const override { return hal::Device::dspic_link; }
  void sense() override { (void)c_.sense(wait_ms_); }
  void act() override { c_.act(); }
  void safe_stop() noexcept override {
    if (stopped_) return;
    stopped_ = true;
    c_.command() = lb::LinkCommand{};  // wheels 0, ring/front/body LEDs off
    c_.act();                          // one last ACTUATOR with the zero command
    (void)c_.shutdown();               // STOP: the firmware stops the wheels, LEDs off
  }
  bool degraded() const override { return c_.degraded(); }
  std::string status() const override {
    const auto& n = c_.counters();
    std::string s = c_.degraded() ? c_.last_error() + "; " : std::string();
    return s + "sensor frames " + std::to_string(n.sensor_frames) + ", missed " + std::to_string(n.missed_steps) +
           ", bad crc " + std::to_string(n.bad_crc) + ", handshakes " + std::to_string(n.handshakes);
  }

 private:
  lb::EpuckLinkClient& c_;
  int wait_ms_;
  bool stopped_ = false;
};

// ---- range and bearing ----
class RabLoopDevice final : public LoopDevice {
 public:
  explicit RabLoopDevice(i2c::RabDriver& d) : d_(d) {}
  hal::Device id() const override { return hal::Device::rab; }
  void sense() override { d_.sense(); }
  void act() override { d_.act(); }
  void safe_stop() noexcept override {
    if (stopped_) return;
    stopped_ = true;
    try {
      d_.silence();
      d_.act();
      d_.stop();  // no further frames; joins the emitter and receiver threads
    } catch (...) {
    }
  }
  bool degraded() const override { return d_.degraded(); }
  std::string status() const override {
    const auto st = d_.stats();
    std::string s = d_.degraded() ? d_.last_error() + "; " : std::string();
    return s + "packets " + std::to_string(st.packets) + ", bus errors " + std::to_string(st.bus_errors);
  }

 private:
  i2c::RabDriver& d_;
  bool stopped_ = false;
};

// ---- ground sensor ----
class GroundLoopDevice final : public LoopDevice {
 public:
  explicit GroundLoopDevice(i2c::GroundSensorDriver& d) : d_(d) {}
  hal::Device id() const override { return hal::Device::ground; }
  void sense() override { (void)d_.sample(); }
  void act() override {}
  void safe_stop() noexcept override {}
  bool degraded() const override { return d_.degraded(); }
  std::string status() const override {
    return (d_.degraded() ? d_.last_error() + "; " : std::string()) + "errors " + std::to_string(d_.errors());
  }

 private:
  i2c::GroundSensorDriver& d_;
};

// ---- RGB LEDs ----
class RgbLoopDevice final : public LoopDevice {
 public:
  explicit RgbLoopDevice(i2c::RgbLedDriver& d) : d_(d) {}
  hal::Device id() const override { return hal::Device::rgb_leds; }
  void sense() override {}
  void act() override { (void)d_.apply(); }
  void safe_stop() noexcept override {
    try {
      (void)d_.off();
    } catch (...) {
    }
  }
  bool degraded() const override { return d_.degraded(); }
  std::string status() const override {
    return (d_.degraded() ? d_.last_error() + "; " : std::string()) + "errors " + std::to_string(d_.errors());
  }

 private:
  i2c::RgbLedDriver& d_;
};

// ---- camera ----
class CameraLoopDevice final : public LoopDevice {
 public:
  explicit CameraLoopDevice(cam::BoardCamera& c) : c_(c) {}
  hal::Device id() const override { return hal::Device::camera; }
  void sense() override { (void)c_.sense(); }
  void act() override {}
  void safe_stop() noexcept override {}
  bool degraded() const override { return c_.degraded(); }
  std::string status() const override {
    return (c_.degraded() ? c_.last_error() + "; " : std::string()) + "frames " + std::to_string(c_.frames()) +
           ", errors " + std::to_string(c_.error_count());
  }

 private:
  cam::BoardCamera& c_;
};

}  // namespace

struct BoardRobot::Impl {
  Log& log;
  std::uint8_t id;
  hal::RandomStream random;

  // Buses, one per distinct spec (the Overo's three I2C devices share one).
  std::map<std::string, std::unique_ptr<i2c::I2cBus>> buses;
  // dsPIC link
  std::unique_ptr<lb::ByteTransport> transport;
  std::optional<lb::CanSocket> can;
  std::unique_ptr<lb::EpuckLinkClient> link;
  std::unique_ptr<lb::LinkProximity> proximity;
  std::unique_ptr<lb::LinkWheels> wheels;
  std::unique_ptr<lb::LinkRingLeds> ring;
  std::unique_ptr<lb::LinkTamLink> tam;
  // I2C drivers
  std::unique_ptr<i2c::RabDriver> rab;
  std::unique_ptr<i2c::GroundSensorDriver> ground;
  std::unique_ptr<i2c::RgbLedDriver> rgb;
  // camera
  std::unique_ptr<cam::BoardCamera> camera;

  std::vector<std::unique_ptr<LoopDevice>> loop;

  // Stand-ins for disabled devices.
  NullWheels null_wheels;
  NullProximity null_proximity;
  NullRingLeds null_ring;
  NullTamLink null_tam;
  NullRab null_rab;
  NullRgbLeds null_rgb;
  NullGround null_ground;
  NullCamera null_camera;

  // Guards (built by devices()).
  std::unique_ptr<GuardedWheels> g_wheels;
  std::unique_ptr<GuardedProximity> g_proximity;
  std::unique_ptr<GuardedRabSensor> g_rab;
  std::unique_ptr<GuardedCamera> g_camera;

  bool stopped = false;

  Impl(Log& l, std::uint8_t robot_id, std::uint64_t seed) : log(l), id(robot_id), random(hal::derive_seed(seed, robot_id)) {}

  i2c::I2cBus& bus(const std::string& spec) {
    auto it = buses.find(spec);
    if (it != buses.end()) return *it->second;
    auto b = i2c::open_i2c_bus(spec);
    auto& ref = *b;
    buses.emplace(spec, std::move(b));
    log.info("i2c bus " + ref.name());
    return ref;
  }
};

BoardRobot::BoardRobot(const RobotConfig& cfg, std::uint8_t robot_id, Log& log)
    : impl_(std::make_unique<Impl>(log, robot_id, cfg.seed)) {
  Impl& m = *impl_;
  const std::string file = cfg_file(cfg);

  // dsPIC link first: the wheels must be stoppable before anything moves.
  if (cfg.link.enabled) {
    if (cfg.link.transport == "serial") {
      m.transport = std::make_unique<lb::SerialPort>(lb::SerialConfig{cfg.link.device, cfg.link.baud, 200});
    } else {
      if (robot_id > 127) throw ConfigError(file, "robot.id", "the CAN link needs a robot ID 0..127");
      m.can.emplace(cfg.link.device, 0x180 + robot_id);
      m.transport = std::make_unique<lb::CanLinkTransport>(*m.can, robot_id);
    }
    lb::ProximityCalibration pcal = lb::ProximityCalibration::full_scale();
    if (!cfg.link.proximity_calibration.empty()) pcal = lb::load_proximity_calibration(cfg.link.proximity_calibration);
    lb::LinkClientConfig lc;
    lc.period_ms = static_cast<std::uint16_t>(cfg.period_ms);  // the firmware's SENSOR pace = the loop's period
    m.link = std::make_unique<lb::EpuckLinkClient>(*m.transport, lc);
    m.proximity = std::make_unique<lb::LinkProximity>(*m.link, pcal);
    m.wheels = std::make_unique<lb::LinkWheels>(*m.link);
    m.ring = std::make_unique<lb::LinkRingLeds>(*m.link);
    m.tam = std::make_unique<lb::LinkTamLink>(*m.link);
    try {
      m.link->connect();
      log.info("dsPIC link up on " + m.link->device() + ", firmware build " +
               std::to_string(m.link->firmware_build_id()));
    } catch (const lb::LinkError& e) {
      if (m.link->state() == lb::EpuckLinkClient::State::failed) throw;  // wrong version: permanent
      log.warn(std::string(e.what()) + "; starting degraded (wheels held at 0), retrying");
    }
    m.loop.push_back(std::make_unique<LinkLoopDevice>(*m.link, cfg.link.timeout_ms));
  } else {
    log.warn("[link] enabled = false: no wheels, proximity, ring LEDs or TAM link");
  }

  if (cfg.rab.enabled) {
    i2c::RabDriverConfig rc;
    rc.address = static_cast<std::uint8_t>(cfg.rab.address);
    rc.tx_power = static_cast<std::uint8_t>(cfg.rab_tx_power);
    if (!cfg.rab.calibration.empty()) rc.range_k = i2c::read_rab_calibration(cfg.rab.calibration).k;
    m.rab = std::make_unique<i2c::RabDriver>(m.bus(bus_spec(cfg, cfg.rab)), rc);
    const auto r = m.rab->start();
    if (!r) log.warn("range and bearing board: " + r.message() + "; starting degraded, retrying");
    m.loop.push_back(std::make_unique<RabLoopDevice>(*m.rab));
  }
  if (cfg.ground.enabled) {
    i2c::GroundCalibration gc;
    if (!cfg.ground.calibration.empty()) gc = i2c::read_ground_calibration(cfg.ground.calibration);
    m.ground = std::make_unique<i2c::GroundSensorDriver>(m.bus(bus_spec(cfg, cfg.ground)), gc,
                                                         static_cast<std::uint8_t>(cfg.ground.address));
    m.loop.push_back(std::make_unique<GroundLoopDevice>(*m.ground));
  }
  if (cfg.rgb_leds.enabled) {
    m.rgb = std::make_unique<i2c::RgbLedDriver>(m.bus(bus_spec(cfg, cfg.rgb_leds)),
                                                static_cast<std::uint8_t>(cfg.rgb_leds.address));
    m.loop.push_back(std::make_unique<RgbLoopDevice>(*m.rgb));
  }
  if (cfg.camera.enabled) {
    cam::CameraCalibration cc = cam::default_calibration();
    if (!cfg.camera.calibration.empty()) cc = cam::load_calibration(cfg.camera.calibration);
    std::unique_ptr<cam::FrameSource> src;
    if (cfg.camera.source == "files") {
      src = std::make_unique<cam::FileFrameSource>(cfg.camera.device, true);
    } else if (cfg.camera.source == "opencv") {
#if defined(TSSWARM_CAMERA_HAVE_OPENCV) && TSSWARM_CAMERA_HAVE_OPENCV
      src = std::make_unique<cam::OpenCvFrameSource>(cfg.camera.device,
                                                     cam::OpenCvOptions{cc.width_px, cc.height_px, true, 2});
#else
      throw ConfigError(file, "camera.source", "camera.source = opencv needs a build with OpenCV videoio");
#endif
    } else {
      src = std::make_unique<cam::V4l2FrameSource>(cfg.camera.device);
    }
    m.camera = std::make_unique<cam::BoardCamera>(std::move(src), cc);
    m.loop.push_back(std::make_unique<CameraLoopDevice>(*m.camera));
  }
}

BoardRobot::~BoardRobot() { safe_stop(); }

std::vector<LoopDevice*> BoardRobot::loop_devices() {
  std::vector<LoopDevice*> v;
  for (auto& d : impl_->loop) v.push_back(d.get());
  return v;
}

hal::Wheels* BoardRobot::raw_wheels() {
  if (impl_->wheels) return impl_->wheels.get();
  return &impl_->null_wheels;
}

hal::RobotDevices BoardRobot::devices(const hal::DeviceHealth& health, const hal::StepClock& clock) {
  Impl& m = *impl_;
  hal::Wheels& w = m.wheels ? static_cast<hal::Wheels&>(*m.wheels) : m.null_wheels;
  hal::ProximitySensors& p = m.proximity ? static_cast<hal::ProximitySensors&>(*m.proximity) : m.null_proximity;
  hal::RabSensor& rx = m.rab ? static_cast<hal::RabSensor&>(*m.rab) : m.null_rab;
  hal::OmniCamera& c = m.camera ? static_cast<hal::OmniCamera&>(*m.camera) : m.null_camera;
  m.g_wheels = std::make_unique<GuardedWheels>(w, health);
  m.g_proximity = std::make_unique<GuardedProximity>(p, health);
  m.g_rab = std::make_unique<GuardedRabSensor>(rx, health);
  m.g_camera = std::make_unique<GuardedCamera>(c, health);
  hal::RgbLeds& rgb = m.rgb ? static_cast<hal::RgbLeds&>(*m.rgb) : m.null_rgb;
  hal::RingLeds& ring = m.ring ? static_cast<hal::RingLeds&>(*m.ring) : m.null_ring;
  hal::RabActuator& tx = m.rab ? static_cast<hal::RabActuator&>(*m.rab) : m.null_rab;
  hal::GroundSensor& g = m.ground ? static_cast<hal::GroundSensor&>(*m.ground) : m.null_ground;
  hal::TamLink& tam = m.tam ? static_cast<hal::TamLink&>(*m.tam) : m.null_tam;
  return {m.id, *m.g_wheels, *m.g_proximity, rgb, ring, tx, *m.g_rab, *m.g_camera, g, tam, clock, m.random};
}

void BoardRobot::safe_stop() noexcept {
  Impl& m = *impl_;
  if (m.stopped) return;
  m.stopped = true;
  // LEDs and emitters first, the dsPIC (wheels) last so that its STOP is the
  // last word on the line.
  for (auto it = m.loop.rbegin(); it != m.loop.rend(); ++it) (*it)->safe_stop();
}

}  // namespace tsswarm::runtime::robot
