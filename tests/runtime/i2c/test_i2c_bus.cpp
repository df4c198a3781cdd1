// The bus layer: helpers, the fake bus and its faults, the Linux bus's errors.
#include <gtest/gtest.h>

#include <cerrno>
#include <stdexcept>

#include "tsswarm/runtime/i2c/fake_i2c_bus.hpp"
#include "tsswarm/runtime/i2c/linux_i2c_bus.hpp"
#include "tsswarm/runtime/i2c/open_bus.hpp"
#include "tsswarm/runtime/i2c/socket_i2c_bus.hpp"

namespace i2c = tsswarm::runtime::i2c;
using i2c::I2cErrc;

namespace {

// Records what it was sent; answers reads with 0xA0, 0xA1, ...
struct EchoModel : i2c::I2cDeviceModel {
  std::vector<std::vector<std::uint8_t>> writes;
  std::size_t reads = 0;
  i2c::I2cResult transfer(std::span<const std::uint8_t> tx, std::span<std::uint8_t> rx) override {
    if (!tx.empty()) writes.emplace_back(tx.begin(), tx.end());
    for (std::size_t i = 0; i < rx.size(); ++i) rx[i] = static_cast<std::uint8_t>(0xA0 + i);
    if (!rx.empty()) ++reads;
    return {};
  }
};

TEST(I2cHelpers, WriteRegAndReadRegsAreOneTransactionEach) {
  i2c::FakeI2cBus bus;
  EchoModel m;
  bus.attach(0x42, m);
  ASSERT_TRUE(i2c::i2c_write_reg(bus, 0x42, 7, 9).ok());
  const std::uint8_t vals[3] = {1, 2, 3};
  ASSERT_TRUE(i2c::i2c_write_regs(bus, 0x42, 0x10, vals).ok());
  std::uint8_t out[4] = {};
  ASSERT_TRUE(i2c::i2c_read_regs(bus, 0x42, 0x05, out).ok());
  std::uint16_t w[2] = {};
  ASSERT_TRUE(i2c::i2c_read_be16(bus, 0x42, 0x00, w).ok());
  EXPECT_EQ(bus.transfers(), 4u);
  ASSERT_EQ(m.writes.size(), 4u);
  EXPECT_EQ(m.writes[0], (std::vector<std::uint8_t>{7, 9}));
  EXPECT_EQ(m.writes[1], (std::vector<std::uint8_t>{0x10, 1, 2, 3}));
  EXPECT_EQ(m.writes[2], (std::vector<std::uint8_t>{0x05}));
  EXPECT_EQ(out[0], 0xA0);
  EXPECT_EQ(out[3], 0xA3);
  EXPECT_EQ(w[0], 0xA0A1);
  EXPECT_EQ(w[1], 0xA2A3);
  const auto log = bus.log();
  ASSERT_EQ(log.size(), 4u);
  EXPECT_EQ(log[2].rx, (std::vector<std::uint8_t>{0xA0, 0xA1, 0xA2, 0xA3}));
}

TEST(I2cHelpers, InvalidArgumentsAreRefusedBeforeTheBus) {
  i2c::FakeI2cBus bus;
  EchoModel m;
  bus.attach(0x42, m);
  EXPECT_EQ(bus.transfer(0x42, {}, {}).code, I2cErrc::invalid_argument);
  std::uint8_t b = 0;
  EXPECT_EQ(i2c::i2c_read(bus, 0x80, {&b, 1}).code, I2cErrc::invalid_argument);
  EXPECT_EQ(i2c::i2c_read(bus, 0x00, {&b, 1}).code, I2cErrc::invalid_argument);
  std::vector<std::uint8_t> big(300);
  const auto r = i2c::i2c_write(bus, 0x42, big);
  EXPECT_EQ(r.code, I2cErrc::invalid_argument);
  EXPECT_NE(r.message().find("longer than 256"), std::string::npos) << r.message();
  EXPECT_EQ(bus.transfers(), 0u);
  EXPECT_TRUE(m.writes.empty());
}

TEST(FakeI2cBus, AbsentDeviceNacks) {
  i2c::FakeI2cBus bus;
  std::uint8_t b = 0;
  const auto r = i2c::i2c_read(bus, 0x33, {&b, 1});
  EXPECT_EQ(r.code, I2cErrc::nack);
  EXPECT_NE(r.message().find("0x33"), std::string::npos) << r.message();
  EXPECT_EQ(bus.failed_transfers(), 1u);
}

TEST(FakeI2cBus, FaultForNTransfersThenRecovery) {
  i2c::FakeI2cBus bus;
  EchoModel m;
  bus.attach(0x42, m);
  bus.inject_fault(0x42, I2cErrc::timeout, 2);
  std::uint8_t b = 0;
  const auto r1 = i2c::i2c_read(bus, 0x42, {&b, 1});
  EXPECT_EQ(r1.code, I2cErrc::timeout);
  EXPECT_NE(r1.message().find("timeout"), std::string::npos);
  EXPECT_EQ(i2c::i2c_read(bus, 0x42, {&b, 1}).code, I2cErrc::timeout);
  EXPECT_EQ(m.reads, 0u) << "a failed transfer must not reach the device";
  EXPECT_TRUE(i2c::i2c_read(bus, 0x42, {&b, 1}).ok());
  EXPECT_EQ(m.reads, 1u);
}

TEST(FakeI2cBus, FaultAfterSomeTransfersAndOtherAddressesUnaffected) {
  i2c::FakeI2cBus bus;
  EchoModel a, c;
  bus.attach(0x20, a);
  bus.attach(0x60, c);
  bus.inject_fault(0x20, I2cErrc::nack, i2c::FakeI2cBus::kForever, 1);
  EXPECT_TRUE(i2c::i2c_write_reg(bus, 0x20, 1, 1).ok());
  for (int i = 0; i < 5; ++i) EXPECT_EQ(i2c::i2c_write_reg(bus, 0x20, 1, 1).code, I2cErrc::nack);
  EXPECT_TRUE(i2c::i2c_write_reg(bus, 0x60, 1, 1).ok());
  bus.clear_faults();
  EXPECT_TRUE(i2c::i2c_write_reg(bus, 0x20, 1, 1).ok());
  EXPECT_EQ(a.writes.size(), 2u);
  EXPECT_EQ(bus.transfers_to(0x20), 7u);
}

TEST(FakeI2cBus, StuckBusFailsEveryAddress) {
  i2c::FakeI2cBus bus;
  EchoModel a, c;
  bus.attach(0x20, a);
  bus.attach(0x60, c);
  bus.inject_bus_fault(I2cErrc::bus_error);
  for (int i = 0; i < 3; ++i) {
    const auto r = i2c::i2c_write_reg(bus, i % 2 == 0 ? 0x20 : 0x60, 1, 1);
    EXPECT_EQ(r.code, I2cErrc::bus_error);
    EXPECT_NE(r.message().find("stuck"), std::string::npos);
  }
  bus.clear_faults();
  EXPECT_TRUE(i2c::i2c_write_reg(bus, 0x60, 1, 1).ok());
}

TEST(LinuxI2cBus, ErrnoMapping) {
  EXPECT_EQ(i2c::i2c_errc_from_errno(ENXIO), I2cErrc::nack);
  EXPECT_EQ(i2c::i2c_errc_from_errno(EREMOTEIO), I2cErrc::nack);
  EXPECT_EQ(i2c::i2c_errc_from_errno(ETIMEDOUT), I2cErrc::timeout);
  EXPECT_EQ(i2c::i2c_errc_from_errno(EAGAIN), I2cErrc::bus_error);
  EXPECT_EQ(i2c::i2c_errc_from_errno(EIO), I2cErrc::bus_error);
  EXPECT_EQ(i2c::i2c_errc_from_errno(EBADF), I2cErrc::io);
}

TEST(LinuxI2cBus, MissingDeviceNamesThePath) {
  try {
    i2c::LinuxI2cBus bus("/nonexistent/i2c-9");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/i2c-9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

TEST(LinuxI2cBus, NotAnAdapterIsRefused) {
  try {
    i2c::LinuxI2cBus bus("/dev/null");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("not an i2c-dev adapter"), std::string::npos) << e.what();
  }
}

TEST(OpenBus, SpecSelectsTheImplementation) {
  auto s = i2c::open_i2c_bus("unix:/tmp/tsswarm-nothing-here.sock");
  EXPECT_EQ(s->name(), "unix:/tmp/tsswarm-nothing-here.sock");
  std::uint8_t b = 0;
  const auto r = i2c::i2c_read(*s, 0x20, {&b, 1});  // no server: a clear error, not a hang
  EXPECT_EQ(r.code, I2cErrc::io);
  EXPECT_NE(r.message().find("connect"), std::string::npos) << r.message();
  EXPECT_THROW(i2c::open_i2c_bus(""), std::runtime_error);
  try {
    (void)i2c::open_i2c_bus("97");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/i2c-97"), std::string::npos) << e.what();
  }
  EXPECT_THROW(i2c::open_i2c_bus("unix:"), std::runtime_error);
}

}  // namespace
