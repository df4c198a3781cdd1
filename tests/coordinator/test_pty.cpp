// The serial port on a pseudo-terminal: raw bytes both ways, the XBee client
// over it (AT commands, ND), and the errors of a bad device.
#include <gtest/gtest.h>

#include <memory>

#include "support/fd_stream.hpp"
#include "support/scripted_xbee.hpp"
#include "tsswarm/coordinator/serial_port.hpp"
#include "tsswarm/coordinator/xbee_client.hpp"

namespace tsswarm::coordinator::test {
namespace {

TEST(CoordSerialPortPty, CarriesEveryByteValueUnchangedBothWays) {
  Pty pty;
  SerialPort port(pty.slave_path, 9600);
  FdStream master(pty.master);
  std::vector<std::uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
  port.write(all);
  std::vector<std::uint8_t> got;
  std::array<std::uint8_t, 512> buf{};
  for (int i = 0; i < 100 && got.size() < 256; ++i) {
    const auto n = master.read(buf, std::chrono::milliseconds(20));
    got.insert(got.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  }
  EXPECT_EQ(got, all) << "raw mode: no CR/LF translation, no XON/XOFF, no echo";
  master.write(all);
  got.clear();
  for (int i = 0; i < 100 && got.size() < 256; ++i) {
    const auto n = port.read(buf, std::chrono::milliseconds(20));
    got.insert(got.end(), buf.begin(), buf.begin() + static_cast<long>(n));
  }
  EXPECT_EQ(got, all);
  EXPECT_EQ(port.read(buf, std::chrono::milliseconds(30)), 0u) << "a read times out";
}

TEST(CoordSerialPortPty, AtCommandsAndDiscoveryWorkOverIt) {
  Pty pty;
  SerialPort port(pty.slave_path, 9600);
  FdStream master(pty.master);
  ScriptedXbee xbee(master);
  xbee.nodes = {{0x0013A200417D1301ull, "TAM1"}, {0x0013A200417D1302ull, "TAM2"}};
  XbeeOptions o;
  o.nd_window_s = 0.5;
  XbeeClient client(port, o);
  std::string ni;
  std::vector<std::string> nodes;
  client.on_node = [&](const xbee::NodeInfo& n) { nodes.push_back(n.ni); };
  client.at("NI", {}, [&](const auto& r) { ni = r ? std::string(r->value.begin(), r->value.end()) : "(none)"; });
  client.discover();
  double t = 0;
  for (int i = 0; i < 100 && (ni.empty() || client.discovering()); ++i) {
    client.poll(t);
    xbee.pump();
    ::usleep(10000);
    t += 0.01;
  }
  EXPECT_EQ(ni, "COORD");
  EXPECT_EQ(nodes, (std::vector<std::string>{"TAM1", "TAM2"}));
}

TEST(CoordSerialPortPty, AHangUpIsAnErrorNamingTheDevice) {
  auto pty = std::make_unique<Pty>();
  SerialPort port(pty->slave_path, 9600);
  const std::string path = pty->slave_path;
  pty.reset();  // the other end goes away, like an unplugged USB adapter
  std::array<std::uint8_t, 16> buf{};
  try {
    (void)port.read(buf, std::chrono::milliseconds(50));
    FAIL() << "no error";
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": the serial device hung up (unplugged?)");
  }
}

TEST(CoordSerialPortErrors, NameTheDevice) {
  try {
    SerialPort p("/nonexistent/ttyUSB7", 9600);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/ttyUSB7: cannot open the XBee's serial port: ", 0), 0u)
        << e.what();
  }
  try {
    SerialPort p("/dev/null", 9600);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/dev/null: not a serial device", 0), 0u) << e.what();
  }
  Pty pty;
  try {
    SerialPort p(pty.slave_path, 12345);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()), pty.slave_path + ": unsupported baud rate 12345");
  }
}

}  // namespace
}  // namespace tsswarm::coordinator::test
