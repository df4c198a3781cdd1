// The bench / HIL bus: transfers over a UNIX socket to a server holding the
// fake bus and its models; errors travel with their kind, errno and text; the
// client recovers when the server comes back; drivers work through it.
#include <gtest/gtest.h>

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>
#include <thread>

#include "tsswarm/runtime/i2c/device_models.hpp"
#include "tsswarm/runtime/i2c/ground_sensor_driver.hpp"
#include "tsswarm/runtime/i2c/model_bench.hpp"
#include "tsswarm/runtime/i2c/open_bus.hpp"
#include "tsswarm/runtime/i2c/rab_driver.hpp"
#include "tsswarm/runtime/i2c/rgb_led_driver.hpp"
#include "tsswarm/runtime/i2c/socket_i2c_bus.hpp"

namespace i2c = tsswarm::runtime::i2c;
using i2c::I2cErrc;

namespace {

std::string sock_path(const char* tag) {
  static std::atomic<int> n{0};
  return (std::filesystem::temp_directory_path() /
          ("tsswarm-i2c-" + std::string(tag) + "-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + ".sock"))
      .string();
}

TEST(SocketI2cBus, RoundTripThroughTheServer) {
  i2c::FakeI2cBus fake;
  i2c::GroundSensorModel g;
  fake.attach(0x60, g);
  g.set_raw({0x1234, 0x5678, 0x9ABC});
  const std::string path = sock_path("rt");
  i2c::I2cSocketServer server(fake, path);
  server.start();
  i2c::SocketI2cBus bus(path);
  EXPECT_EQ(bus.name(), "unix:" + path);
  std::array<std::uint16_t, 3> v{};
  ASSERT_TRUE(i2c::i2c_read_be16(bus, 0x60, 0, v).ok());
  EXPECT_EQ(v, (std::array<std::uint16_t, 3>{0x1234, 0x5678, 0x9ABC}));
  // A write-only and a read-only transfer.
  const std::uint8_t ptr[1] = {2};
  ASSERT_TRUE(i2c::i2c_write(bus, 0x60, ptr).ok());
  std::uint8_t two[2] = {};
  ASSERT_TRUE(i2c::i2c_read(bus, 0x60, two).ok());
  EXPECT_EQ(two[0], 0x56);
  EXPECT_EQ(server.requests_served(), 3u);
  EXPECT_EQ(fake.transfers(), 3u);
  server.stop();
  EXPECT_FALSE(std::filesystem::exists(path)) << "the socket file is removed";
}

TEST(SocketI2cBus, ErrorsKeepTheirKindErrnoAndText) {
  i2c::FakeI2cBus fake;
  i2c::GroundSensorModel g;
  fake.attach(0x60, g);
  const std::string path = sock_path("err");
  i2c::I2cSocketServer server(fake, path);
  server.start();
  i2c::SocketI2cBus bus(path);
  std::uint8_t b[2] = {};
  for (I2cErrc code : {I2cErrc::nack, I2cErrc::timeout, I2cErrc::bus_error}) {
    fake.inject_fault(0x60, code, 1);
    const auto r = i2c::i2c_read_regs(bus, 0x60, 0, b);
    EXPECT_EQ(r.code, code);
    EXPECT_NE(r.sys_errno, 0);
    EXPECT_NE(r.message().find("unix:" + path), std::string::npos) << r.message();
    EXPECT_NE(r.message().find("injected"), std::string::npos) << r.message();
  }
  const auto absent = i2c::i2c_read(bus, 0x33, b);
  EXPECT_EQ(absent.code, I2cErrc::nack);
  EXPECT_TRUE(i2c::i2c_read_regs(bus, 0x60, 0, b).ok()) << "the connection survives device errors";
}

TEST(SocketI2cBus, ServerGoneIsAnIoErrorAndTheClientReconnects) {
  i2c::FakeI2cBus fake;
  i2c::GroundSensorModel g;
  fake.attach(0x60, g);
  const std::string path = sock_path("re");
  auto server = std::make_unique<i2c::I2cSocketServer>(fake, path);
  server->start();
  i2c::SocketI2cBus bus(path, std::chrono::milliseconds(2000));
  std::uint8_t b[2] = {};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, 0x60, 0, b).ok());
  server.reset();
  const auto r = i2c::i2c_read_regs(bus, 0x60, 0, b);
  EXPECT_EQ(r.code, I2cErrc::io);
  EXPECT_NE(r.message().find("unix:" + path), std::string::npos) << r.message();
  server = std::make_unique<i2c::I2cSocketServer>(fake, path);
  server->start();
  EXPECT_TRUE(i2c::i2c_read_regs(bus, 0x60, 0, b).ok());
}

TEST(SocketI2cBus, SilentServerIsATimeout) {
  const std::string path = sock_path("silent");
  const int l = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(l, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  ASSERT_EQ(::bind(l, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ASSERT_EQ(::listen(l, 1), 0);  // accepts in the backlog, never answers
  i2c::SocketI2cBus bus(path, std::chrono::milliseconds(50));
  std::uint8_t b = 0;
  const auto r = i2c::i2c_read(bus, 0x20, {&b, 1});
  EXPECT_EQ(r.code, I2cErrc::timeout);
  EXPECT_NE(r.message().find("no answer within 50 ms"), std::string::npos) << r.message();
  ::close(l);
  ::unlink(path.c_str());
}

TEST(SocketI2cBus, MalformedRequestDropsTheClientOnly) {
  i2c::FakeI2cBus fake;
  i2c::GroundSensorModel g;
  fake.attach(0x60, g);
  const std::string path = sock_path("bad");
  i2c::I2cSocketServer server(fake, path);
  server.start();
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::snprintf(a.sun_path, sizeof a.sun_path, "%s", path.c_str());
  ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  const char junk[8] = {'G', 'E', 'T', ' ', '/', ' ', 'H', 'T'};
  ASSERT_EQ(::write(fd, junk, sizeof junk), 8);
  char c;
  EXPECT_EQ(::read(fd, &c, 1), 0) << "the server closes a client that is out of step";
  ::close(fd);
  EXPECT_EQ(server.malformed_requests(), 1u);
  i2c::SocketI2cBus bus(path);
  std::uint8_t b[2] = {};
  EXPECT_TRUE(i2c::i2c_read_regs(bus, 0x60, 0, b).ok());
}

TEST(ModelBench, RobotDriversThroughTheSocketBus) {
  i2c::ModelBenchConfig cfg;
  cfg.socket_path = sock_path("bench");
  cfg.real_time_air = false;
  i2c::BenchNeighbour n;
  n.payload = {7, 0, 0, 0};
  n.bearing_rad = -1.0;
  n.range_cm = 25.0;
  cfg.neighbour = n;
  cfg.ground_raw = {10, 20, 30};
  i2c::ModelBench bench(cfg);
  bench.start();
  auto bus = i2c::open_i2c_bus("unix:" + cfg.socket_path);

  i2c::GroundSensorDriver ground(*bus, i2c::GroundCalibration{{0, 0, 0}, {40, 40, 40}});
  ASSERT_TRUE(ground.sample().ok());
  EXPECT_DOUBLE_EQ(ground.read()[1], 0.5);

  i2c::RgbLedDriver leds(*bus);
  leds.set_all(tsswarm::hal::Colour::yellow);
  ASSERT_TRUE(leds.apply().ok());
  EXPECT_EQ(bench.leds().leds()[0], (std::array<std::uint8_t, 3>{255, 255, 0}));

  auto emit = std::make_unique<i2c::ManualTicker>();
  auto poll = std::make_unique<i2c::ManualTicker>();
  auto* e = emit.get();
  auto* p = poll.get();
  i2c::RabDriver rab(*bus, {}, std::move(emit), std::move(poll));
  ASSERT_TRUE(rab.start().ok());
  EXPECT_EQ(bench.rab().data_bits(), 32u);
  rab.send_all({1, 2, 3, 4});
  rab.act();
  ASSERT_TRUE(e->run(1));
  bench.advance_ms(100);  // 100 ms of air: our frame goes out, one neighbour message comes in
  EXPECT_EQ(bench.frames_emitted(), 1u);
  EXPECT_EQ(bench.last_emitted_data(), 0x04030201u);
  ASSERT_TRUE(p->run(1));
  rab.sense();
  ASSERT_EQ(rab.packets().size(), 1u);
  EXPECT_EQ(rab.packets()[0].data[0], 7u);
  EXPECT_NEAR(rab.packets()[0].bearing_rad, -1.0, 1e-4);
  EXPECT_NEAR(rab.packets()[0].range_cm, 25.0, 0.2);  // raw is an integer
  rab.stop();
  bench.stop();
}

}  // namespace
