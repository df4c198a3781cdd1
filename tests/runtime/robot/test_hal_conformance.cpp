// HAL conformance: ONE typed suite run against both back-ends, sim-hal's
// devices and the linux-board drivers on their fake buses (the RAB board
// model running the real firmware/rab logic, the dsPIC firmware logic behind
// a pty, the ground and LED register models, the blob detector on a rendered
// frame). Each test sets up the same physical situation in both worlds and
// checks that a controller would read the same units, ranges and angle
// conventions. docs/runtime/robot.md, "HAL conformance", lists what is and
// is not covered.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "tsswarm/hal/robot_devices.hpp"
#include "conformance_backends.hpp"

namespace hal = tsswarm::hal;
using namespace tsswarm::conformance;

namespace {

constexpr double kPi = std::numbers::pi;

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2 * kPi);
  if (d > kPi) d -= 2 * kPi;
  if (d < -kPi) d += 2 * kPi;
  return std::abs(d);
}

template <class B>
class HalConformance : public ::testing::Test {
 protected:
  B b;
};

using Backends = ::testing::Types<SimBackend, BoardBackend>;

struct BackendNames {
  template <class T>
  static std::string GetName(int) {
    return T::kName;
  }
};

}  // namespace

TYPED_TEST_SUITE(HalConformance, Backends, BackendNames);

// ---- range and bearing ----

TYPED_TEST(HalConformance, RabPacketFromARobot20cmStraightAhead) {
  const hal::RabPayload p{7, 0x12, 0x34, 0xFE};
  const auto pk = this->b.rab_from(20.0, 0.0, p);
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_EQ(pk[0].data, p) << "DATA[0] first, same byte order";
  EXPECT_NEAR(pk[0].range_cm, 20.0, 0.3) << "cm, centre to centre";
  EXPECT_NEAR(pk[0].bearing_rad, 0.0, 0.01);
}

TYPED_TEST(HalConformance, RabPacketFromARobot20cmToTheLeftHasPositiveBearing) {
  const hal::RabPayload p{9, 1, 2, 3};
  const auto pk = this->b.rab_from(20.0, kPi / 2, p);
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_NEAR(pk[0].bearing_rad, kPi / 2, 0.01) << "rad, CCW: left is +pi/2";
  EXPECT_NEAR(pk[0].range_cm, 20.0, 0.3);
}

TYPED_TEST(HalConformance, RabBearingBehindRightIsNegativeAndInMinusPiPi) {
  const auto pk = this->b.rab_from(35.0, -3 * kPi / 4, {1, 0, 0, 0});
  ASSERT_EQ(pk.size(), 1u);
  EXPECT_NEAR(pk[0].bearing_rad, -3 * kPi / 4, 0.01) << "sign-extended, not ~+2.36 rad";
  EXPECT_NEAR(pk[0].range_cm, 35.0, 0.6);
  const auto back = this->b.rab_from(30.0, kPi - 0.002, {1, 0, 0, 0});
  ASSERT_EQ(back.size(), 1u);
  EXPECT_GT(back[0].bearing_rad, -kPi);
  EXPECT_LE(back[0].bearing_rad, kPi);
  EXPECT_LT(angle_diff(back[0].bearing_rad, kPi), 0.01);
}

TYPED_TEST(HalConformance, RabSendOnEmitterThreeReachesTheLeftOnly) {
  // hal: emitter k covers bearings [30k - 15, 30k + 15) deg, CCW; 3 = left.
  EXPECT_TRUE(this->b.send_on_reaches(3, kPi / 2));
  EXPECT_FALSE(this->b.send_on_reaches(3, 0.0));
  EXPECT_TRUE(this->b.send_on_reaches(0, 0.0));
  EXPECT_TRUE(this->b.send_on_reaches(9, -kPi / 2));
  EXPECT_FALSE(this->b.send_on_reaches(9, kPi / 2));
}

// ---- proximity ----

TYPED_TEST(HalConformance, ProximityContactReadsOneAtTheSensorsMountingAngle) {
  for (const int sensor : {0, 2, 5, 7}) {
    const auto r = this->b.proximity_contact(sensor);
    for (std::size_t i = 0; i < hal::kProximityCount; ++i)
      EXPECT_DOUBLE_EQ(r[i].angle_rad, hal::kProximityAngleRad[i]) << "sensor " << i;
    EXPECT_NEAR(r[static_cast<std::size_t>(sensor)].value, 1.0, 1e-9) << "contact = 1, sensor " << sensor;
    for (const auto& x : r) {
      EXPECT_GE(x.value, 0.0);
      EXPECT_LE(x.value, 1.0);
    }
  }
}

TYPED_TEST(HalConformance, ProximityWithNothingInRangeReadsZero) {
  const auto r = this->b.proximity_clear();
  for (std::size_t i = 0; i < hal::kProximityCount; ++i) {
    EXPECT_NEAR(r[i].value, 0.0, 1e-9) << i;
    EXPECT_DOUBLE_EQ(r[i].angle_rad, hal::kProximityAngleRad[i]);
  }
  // Sensor 0 is front-right (negative angle), sensor 7 front-left.
  EXPECT_LT(r[0].angle_rad, 0.0);
  EXPECT_GT(r[7].angle_rad, 0.0);
}

// ---- camera ----

TYPED_TEST(HalConformance, CyanBlobAheadAndToTheLeft) {
  for (const double angle : {0.0, kPi / 2, -kPi / 3}) {
    const auto blobs = this->b.blobs_of(hal::Colour::cyan, 20.0, angle);
    ASSERT_FALSE(blobs.empty()) << angle;
    // The sim sees the three LEDs of a robot (3.5 cm off its centre); the
    // board sees the LED it was shown: the nearest in angle is compared.
    const hal::Blob* best = &blobs[0];
    for (const auto& bl : blobs)
      if (angle_diff(bl.angle_rad, angle) < angle_diff(best->angle_rad, angle)) best = &bl;
    EXPECT_EQ(best->colour, hal::Colour::cyan);
    EXPECT_LT(angle_diff(best->angle_rad, angle), 0.2) << "rad, CCW, 0 = front; wanted " << angle;
    EXPECT_NEAR(best->distance_cm, 20.0, 4.0) << "cm";
    for (const auto& bl : blobs) {
      EXPECT_GT(bl.angle_rad, -kPi);
      EXPECT_LE(bl.angle_rad, kPi);
    }
  }
}

TYPED_TEST(HalConformance, NoBlobBeyondTheCameraRange) {
  EXPECT_TRUE(this->b.blobs_of(hal::Colour::magenta, 45.0, 0.5).empty()) << "range 33.5 cm";
}

// ---- wheels ----

TYPED_TEST(HalConformance, WheelCommandsAreClampedTheSameWay) {
  struct Case {
    double l, r, want_l, want_r;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Case> cases = {
      {5.0, -3.0, 5.0, -3.0},
      {20.0, -20.0, hal::kMaxWheelSpeedCmS, -hal::kMaxWheelSpeedCmS},
      {12.9, -12.9, 12.9, -12.9},
      {nan, 7.0, 0.0, 7.0},
      {0.0, 0.0, 0.0, 0.0},
  };
  for (const auto& c : cases) {
    const auto s = this->b.wheels(c.l, c.r);
    EXPECT_DOUBLE_EQ(s.left_cm_s, c.want_l) << c.l;
    EXPECT_DOUBLE_EQ(s.right_cm_s, c.want_r) << c.r;
  }
}

TYPED_TEST(HalConformance, AppliedWheelSpeedMatchesTheCommand) {
  // What actually drives the motors (sim: the kinematics' input; board: the
  // firmware's stepper target) within the board's 1-step/s quantisation.
  const auto a = this->b.applied_wheels(20.0, -4.0);
  EXPECT_NEAR(a.left_cm_s, hal::kMaxWheelSpeedCmS, 0.013);
  EXPECT_NEAR(a.right_cm_s, -4.0, 0.013);
}

// ---- ground sensor ----

TYPED_TEST(HalConformance, GroundWhiteIsOneBlackIsZero) {
  for (const double x : this->b.ground(1.0)) EXPECT_NEAR(x, 1.0, 1e-9);
  for (const double x : this->b.ground(0.0)) EXPECT_NEAR(x, 0.0, 1e-9);
}

// ---- RGB LEDs ----

TYPED_TEST(HalConformance, RgbLedsReportTheColourSet) {
  EXPECT_EQ(this->b.rgb_after(hal::Colour::yellow), hal::Colour::yellow);
  EXPECT_EQ(this->b.rgb_after(hal::Colour::off), hal::Colour::off);
}
