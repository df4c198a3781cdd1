// The proximity calibration: file format and errors, and the procedure
// against the REAL firmware logic with scripted readings.
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "link_test_util.hpp"
#include "tsswarm/lb/link/calibrate_proximity.hpp"

namespace tsswarm::lb::test {
namespace {

std::string parse_error(const std::string& text) {
  try {
    (void)parse_proximity_calibration(text, "prox.toml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(LbLinkProxCalFile, RoundTrip) {
  ProximityCalibration c;
  c.no_obstacle = {1, 2, 3, 4, 5, 6, 7, 8};
  c.contact = {3000, 3001, 3002, 3003, 3004, 3005, 3006, 4095};
  c.samples = 20;
  const auto back = parse_proximity_calibration(format_proximity_calibration(c), "x");
  EXPECT_EQ(back.no_obstacle, c.no_obstacle);
  EXPECT_EQ(back.contact, c.contact);
  EXPECT_EQ(back.samples, 20);
  const std::string path = ::testing::TempDir() + "prox_cal_" + std::to_string(::getpid()) + ".toml";
  save_proximity_calibration(c, path);
  EXPECT_EQ(load_proximity_calibration(path).contact, c.contact);
  std::remove(path.c_str());
}

TEST(LbLinkProxCalFile, ErrorsNameFileLineAndKey) {
  const std::string ok_none = "no_obstacle = [1,2,3,4,5,6,7,8]\n";
  const std::string ok_contact = "contact = [900,900,900,900,900,900,900,900]\n";
  EXPECT_NE(parse_error("format = 1\n" + ok_none).find("prox.toml: contact: missing"), std::string::npos);
  EXPECT_NE(parse_error(ok_none + ok_contact).find("prox.toml: format: missing"), std::string::npos);
  EXPECT_NE(parse_error("format = 2\n").find("prox.toml:1: format: only format 1"), std::string::npos);
  EXPECT_NE(parse_error("format = 1\nno_obstacle = [1,2,3]\n").find("prox.toml:2: no_obstacle: 3 values, expected 8"),
            std::string::npos);
  EXPECT_NE(parse_error("format = 1\ncontact = [1,2,3,4,5,6,7,9000]\n").find("prox.toml:2: contact: value 9000"),
            std::string::npos);
  EXPECT_NE(parse_error("format = 1\ncontact = [1,2,x,4,5,6,7,8]\n").find("prox.toml:2: contact: 'x' is not an integer"),
            std::string::npos);
  EXPECT_NE(parse_error("# c\n\nformat = 1\ngain = 3\n").find("prox.toml:4: gain: unknown key"), std::string::npos);
  EXPECT_NE(parse_error("format = 1\nnonsense\n").find("prox.toml:2: expected 'key = value'"), std::string::npos);
  const std::string low = "format = 1\n" + ok_none + "contact = [900,900,900,30,900,900,900,900]\n";
  EXPECT_NE(parse_error(low).find("prox.toml: sensor 3: contact reading 30"), std::string::npos) << parse_error(low);
  EXPECT_NO_THROW(parse_proximity_calibration("format = 1 # ok\n" + ok_none + ok_contact, "p"));
  try {
    (void)load_proximity_calibration("/nonexistent/prox.toml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/prox.toml: cannot open"), std::string::npos);
  }
}

// The operator script: set the peer's readings for each step, then confirm.
struct Script {
  PicPeer& peer;
  std::array<std::uint16_t, 8> none;
  std::array<std::uint16_t, 8> contact;
  std::vector<std::string> said;
  bool ready(int step) {
    std::array<std::uint16_t, 8> r = none;
    if (step >= 2) r[static_cast<std::size_t>(step - 2)] = contact[static_cast<std::size_t>(step - 2)];
    peer.set_reflected(r);
    return true;
  }
};

TEST(LbLinkProxCalRun, MeasuresEveryStepThroughTheLink) {
  PtyLink l;
  l.client.connect();
  Script s{l.peer, {20, 21, 22, 23, 24, 25, 26, 27}, {3000, 2800, 2900, 2500, 2000, 2600, 2700, 2999}, {}};
  ProximityCalibrationRun run;
  run.samples = 3;
  run.wait_ms = kTestWaitMs;
  run.max_wait_steps = 5;
  CalibrationOperator op{[&](const std::string& t) { s.said.push_back(t); }, [&](int step) { return s.ready(step); }};
  const auto cal = calibrate_proximity(l.client, run, op);
  EXPECT_EQ(cal.no_obstacle, s.none);
  EXPECT_EQ(cal.contact, s.contact);
  EXPECT_EQ(cal.samples, 3);
  ASSERT_GE(s.said.size(), 18u);
  EXPECT_NE(s.said[0].find("Step 1/9: remove every obstacle"), std::string::npos) << s.said[0];
  EXPECT_NE(s.said[2].find("Step 2/9: hold a white card in contact with proximity sensor 0 (-17 deg"),
            std::string::npos)
      << s.said[2];
  EXPECT_FALSE(l.client.degraded());
}

TEST(LbLinkProxCalRun, AContactThatIsNotSeenIsRejectedNamingTheSensor) {
  PtyLink l;
  l.client.connect();
  Script s{l.peer, {20, 20, 20, 20, 20, 20, 20, 20}, {3000, 3000, 3000, 25, 3000, 3000, 3000, 3000}, {}};
  ProximityCalibrationRun run;
  run.samples = 2;
  run.wait_ms = kTestWaitMs;
  CalibrationOperator op{[](const std::string&) {}, [&](int step) { return s.ready(step); }};
  try {
    (void)calibrate_proximity(l.client, run, op);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("sensor 3: contact reading 25"), std::string::npos) << e.what();
  }
}

TEST(LbLinkProxCalRun, ASilentDsPicAbortsWithTheLinkError) {
  PtyLink l;
  l.client.connect();
  l.peer.set_silent(true);
  ProximityCalibrationRun run;
  run.samples = 2;
  run.wait_ms = kTestWaitMs;
  CalibrationOperator op{[](const std::string&) {}, [](int) { return true; }};
  try {
    (void)calibrate_proximity(l.client, run, op);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("silent"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tsswarm::lb::test
