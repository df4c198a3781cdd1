// Calibration files: format, round trip, and errors naming file and key.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "tsswarm/runtime/i2c/calibration_file.hpp"

namespace i2c = tsswarm::runtime::i2c;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CalibrationFile, RabParsesAndRoundTrips) {
  const auto c = i2c::parse_rab_calibration("# comment\n\nk = 0.0867438559  # default\nmean_raw = 1034.5\n", "rab.toml");
  EXPECT_DOUBLE_EQ(c.k, 0.0867438559);
  const std::string text = i2c::format_rab_calibration({0.125}, "line one\nline two");
  EXPECT_EQ(text, "# line one\n# line two\nk = 0.125\n");
  EXPECT_DOUBLE_EQ(i2c::parse_rab_calibration(text, "x").k, 0.125);
}

TEST(CalibrationFile, RabErrorsNameFileAndKey) {
  EXPECT_EQ(error_of([] { i2c::parse_rab_calibration("# nothing\n", "rab.toml"); }), "rab.toml: key `k`: missing");
  EXPECT_NE(error_of([] { i2c::parse_rab_calibration("k = abc\n", "rab.toml"); }).find("rab.toml:1: key `k`: `abc` is not a number"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_rab_calibration("k = -1\n", "rab.toml"); }).find("key `k`: must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_rab_calibration("k = 1\nk = 2\n", "rab.toml"); }).find("rab.toml:2: key `k`: defined twice"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_rab_calibration("kk = 1\n", "rab.toml"); }).find("key `kk`: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_rab_calibration("[rab]\nk = 1\n", "rab.toml"); }).find("rab.toml:1: expected `key = value`"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::read_rab_calibration("/nonexistent/rab.toml"); }).find("/nonexistent/rab.toml: cannot open"),
            std::string::npos);
}

TEST(CalibrationFile, GroundParsesNormalisesAndRejects) {
  const auto g = i2c::parse_ground_calibration("black = [100, 200, 300]\nwhite = [900, 1000, 1100,]\n", "g.toml");
  EXPECT_DOUBLE_EQ(g.black[1], 200);
  EXPECT_DOUBLE_EQ(g.white[2], 1100);
  const auto v = g.normalise({500, 0, 2000});
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 0.0);  // clamped
  EXPECT_DOUBLE_EQ(v[2], 1.0);  // clamped
  EXPECT_NE(error_of([] { i2c::parse_ground_calibration("black = [1, 2]\nwhite = [3, 4, 5]\n", "g.toml"); })
                .find("g.toml: key `black`: expected 3 numbers, got 2"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_ground_calibration("black = [1, 2, 3]\n", "g.toml"); }).find("key `white`: missing"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_ground_calibration("black = [1, 2, 3]\nwhite = [1, 9, 9]\n", "g.toml"); })
                .find("cell 0 reads the same"),
            std::string::npos);
  EXPECT_NE(error_of([] { i2c::parse_ground_calibration("black = [1, 2, 3\nwhite = [1, 9, 9]\n", "g.toml"); })
                .find("g.toml:1: key `black`: unterminated array"),
            std::string::npos);
}

TEST(CalibrationFile, WriteThenReadBack) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("tsswarm-i2c-cal-" + std::to_string(::getpid()) + ".toml")).string();
  i2c::GroundCalibration g;
  g.black = {10.5, 20, 30};
  g.white = {800, 900.25, 1000};
  i2c::write_text_file(path, i2c::format_ground_calibration(g, "test"));
  const auto r = i2c::read_ground_calibration(path);
  EXPECT_EQ(r.black, g.black);
  EXPECT_EQ(r.white, g.white);
  std::remove(path.c_str());
  EXPECT_NE(error_of([] { i2c::write_text_file("/nonexistent-dir/x.toml", "k = 1\n"); }).find("/nonexistent-dir/x.toml"),
            std::string::npos);
}

}  // namespace
