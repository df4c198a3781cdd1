// Command-line overrides: applied after the file with the same type rules and
// checks; errors name the option.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/overrides.hpp"

namespace tsswarm::app {
namespace {

const NamedOverride& named(std::string_view option) {
  for (const auto& n : named_overrides())
    if (n.option == option) return n;
  throw std::logic_error("no option " + std::string(option));
}

Experiment base() { return parse_experiment_text("[swarm]\nrobots = 20\nseed = 1\n", "test.toml"); }

// Applies, validates and builds; returns the error.
ExperimentError error_of(std::vector<Override> ovs) {
  try {
    Experiment e = base();
    apply_overrides(e, ovs);
    validate_experiment(e);
    (void)build_world(e);
  } catch (const ExperimentError& err) {
    return err;
  }
  ADD_FAILURE() << "no error";
  return ExperimentError("", "", "");
}

void expect_error(std::vector<Override> ovs, const std::string& where, const std::string& key,
                  const std::string& words) {
  const ExperimentError err = error_of(std::move(ovs));
  EXPECT_EQ(err.where(), where) << err.what();
  EXPECT_EQ(err.key(), key) << err.what();
  EXPECT_EQ(err.line(), 0) << err.what();
  EXPECT_EQ(std::string(err.what()).rfind(where + ": ", 0), 0u) << err.what();
  EXPECT_NE(std::string(err.what()).find(words), std::string::npos) << err.what();
}

TEST(Overrides, EveryNamedOptionSetsAKnownKey) {
  Experiment e = base();
  for (const auto& n : named_overrides()) {
    SCOPED_TRACE(std::string(n.option));
    EXPECT_TRUE(n.option.starts_with("--"));
    EXPECT_FALSE(n.help.empty());
    // Parsing a harmless value through each proves the key exists.
    const std::string value = n.key == "swarm.robots" ? "3" : n.key == "arena.sides" ? "6" : "1";
    EXPECT_NO_THROW(apply_overrides(e, std::vector<Override>{make_override(n, value)}));
  }
}

TEST(Overrides, NamedOptionsApply) {
  Experiment e = base();
  const std::vector<Override> ovs = {
      make_override(named("--robots"), "5"),         make_override(named("--seed"), "77"),
      make_override(named("--duration"), "12.5"),    make_override(named("--sides"), "8"),
      make_override(named("--side"), "1"),           make_override(named("--threads"), "0"),
      make_override(named("--rab-loss"), "0.25"),    make_override(named("--rab-noise"), "2"),
      make_override(named("--bearing-noise"), "0.1"), make_override(named("--realistic-rab-noise"), ""),
      make_override(named("--camera-noise"), "1.5"),
  };
  apply_overrides(e, ovs);
  EXPECT_EQ(e.world.robots, 5);
  EXPECT_EQ(e.world.seed, 77u);
  // A run's seed from a batch (derived seeds use all 64 bits) is accepted as is.
  Experiment big = base();
  const std::vector<Override> big_seed = {make_override(named("--seed"), "9977752331369882244")};
  apply_overrides(big, big_seed);
  EXPECT_EQ(big.world.seed, 9977752331369882244ull);
  EXPECT_EQ(e.duration_s, 12.5);
  EXPECT_EQ(e.world.arena.sides, 8);
  EXPECT_EQ(e.world.arena.side_m, 1.0);  // an integer is fine for a float
  EXPECT_EQ(e.world.threads, 0);
  EXPECT_EQ(e.world.rab.loss_probability, 0.25);
  EXPECT_EQ(e.world.rab.range_noise_stddev_cm, 2.0);
  EXPECT_EQ(e.world.rab.bearing_noise_stddev_rad, 0.1);
  EXPECT_TRUE(e.world.rab.realistic_range_noise);
  EXPECT_EQ(e.world.camera.distance_noise_stddev_cm, 1.5);
  EXPECT_EQ(e.origins.at("swarm.robots"), "--robots 5");
  EXPECT_EQ(e.origins.at("rab.realistic_range_noise"), "--realistic-rab-noise");
  EXPECT_NO_THROW(validate_experiment(e));
}

TEST(Overrides, OverridesWinOverTheFileAndLaterOnesWin) {
  Experiment e = base();
  apply_overrides(e, std::vector<Override>{make_override(named("--robots"), "7"), parse_set("swarm.robots=9")});
  EXPECT_EQ(e.world.robots, 9);
  EXPECT_EQ(e.origins.at("swarm.robots"), "--set swarm.robots=9");
}

TEST(Overrides, SetTakesAnyKey) {
  Experiment e = base();
  apply_overrides(e, std::vector<Override>{
                         parse_set("rab.max_packets=10"),
                         parse_set("controller.led=red"),  // bare word = string
                         parse_set("name=\"quoted\""),
                         parse_set("tam_colours=[\"blue\", \"red\", \"green\"]"),
                         parse_set("camera.occlusion=true"),
                         parse_set("proximity.range_m = 0.04"),  // spaces around '=' are fine
                     });
  EXPECT_EQ(e.world.rab.max_packets, 10);
  EXPECT_EQ(e.walk.led, hal::Colour::red);
  EXPECT_EQ(e.name, "quoted");
  EXPECT_EQ(e.world.tam_colours,
            (std::vector<hal::Colour>{hal::Colour::blue, hal::Colour::red, hal::Colour::green}));
  EXPECT_TRUE(e.world.camera.occlusion);
  EXPECT_EQ(e.world.proximity.range_m, 0.04);
  EXPECT_EQ(e.origins.at("tam_colours[2]"), "--set tam_colours=[\"blue\", \"red\", \"green\"]");
}

TEST(Overrides, ReplacedColourListForgetsTheFileOrigins) {
  Experiment e = parse_experiment_text("tam_colours = [\"red\", \"green\", \"blue\"]\n", "test.toml");
  apply_overrides(e, std::vector<Override>{parse_set("tam_colours=[\"red\"]")});
  EXPECT_TRUE(e.origins.contains("tam_colours[0]"));
  EXPECT_FALSE(e.origins.contains("tam_colours[1]"));
}

TEST(Overrides, BadSetSyntax) {
  EXPECT_THROW((void)parse_set("rab.max_packets"), ExperimentError);
  EXPECT_THROW((void)parse_set("=5"), ExperimentError);
  EXPECT_THROW((void)parse_set(""), ExperimentError);
  try {
    (void)parse_set("rab.max_packets10");
  } catch (const ExperimentError& e) {
    EXPECT_EQ(e.where(), "--set rab.max_packets10");
    EXPECT_NE(std::string(e.what()).find("KEY=VALUE"), std::string::npos);
  }
}

TEST(Overrides, UnknownKey) {
  expect_error({parse_set("rab.maxpackets=3")}, "--set rab.maxpackets=3", "rab.maxpackets", "unknown key");
  expect_error({parse_set("robots=3")}, "--set robots=3", "robots", "unknown key");
  expect_error({parse_set("ground.patch=[]")}, "--set ground.patch=[]", "ground.patch", "experiment file");
}

TEST(Overrides, WrongTypes) {
  expect_error({make_override(named("--robots"), "2.5")}, "--robots 2.5", "swarm.robots", "expected an integer");
  expect_error({make_override(named("--robots"), "many")}, "--robots many", "swarm.robots",
               "expected an integer, got a string");
  expect_error({make_override(named("--seed"), "-4")}, "--seed -4", "swarm.seed", "negative");
  expect_error({make_override(named("--seed"), "18446744073709551616")}, "--seed 18446744073709551616", "swarm.seed",
               "below 2^64");
  expect_error({parse_set("swarm.seed=\"12x\"")}, "--set swarm.seed=\"12x\"", "swarm.seed", "below 2^64");
  expect_error({make_override(named("--side"), "wide")}, "--side wide", "arena.side_m", "expected a number");
  expect_error({make_override(named("--side"), "0.9.1")}, "--side 0.9.1", "arena.side_m", "expected a number");
  expect_error({make_override(named("--duration"), "")}, "--duration ", "duration_s", "expected a number");
  expect_error({parse_set("rab.max_packets=abc")}, "--set rab.max_packets=abc", "rab.max_packets",
               "expected an integer");
  expect_error({parse_set("rab.occlusion=1")}, "--set rab.occlusion=1", "rab.occlusion", "expected a boolean");
  expect_error({parse_set("controller.led=purple")}, "--set controller.led=purple", "controller.led",
               "unknown colour");
  expect_error({parse_set("tam_colours=red")}, "--set tam_colours=red", "tam_colours", "expected an array");
  expect_error({parse_set("duration_s=1\nrobots=2")}, "--set duration_s=1\nrobots=2", "duration_s", "one line");
}

TEST(Overrides, ImpossibleValuesNameTheOption) {
  // App-level checks...
  expect_error({make_override(named("--duration"), "0")}, "--duration 0", "duration_s", "greater than 0");
  expect_error({make_override(named("--duration"), "nan")}, "--duration nan", "duration_s", "finite");
  // ...and the world's, located through the origins.
  expect_error({make_override(named("--robots"), "0")}, "--robots 0", "swarm.robots", "");
  expect_error({make_override(named("--robots"), "300")}, "--robots 300", "swarm.robots", "");
  expect_error({make_override(named("--sides"), "2")}, "--sides 2", "arena.sides", "");
  expect_error({make_override(named("--side"), "-1")}, "--side -1", "arena.side_m", "");
  expect_error({make_override(named("--rab-loss"), "2")}, "--rab-loss 2", "rab.loss_probability", "");
  expect_error({make_override(named("--rab-noise"), "-1")}, "--rab-noise -1", "rab.range_noise_stddev_cm", "");
  expect_error({make_override(named("--bearing-noise"), "-1")}, "--bearing-noise -1",
               "rab.bearing_noise_stddev_rad", "");
  expect_error({make_override(named("--camera-noise"), "-1")}, "--camera-noise -1",
               "camera.distance_noise_stddev_cm", "");
  expect_error({make_override(named("--threads"), "-2")}, "--threads -2", "swarm.threads", "");
  // The World constructor's error too.
  expect_error({make_override(named("--side"), "0.3"), make_override(named("--robots"), "200")}, "--robots 200",
               "swarm.robots", "");
}

}  // namespace
}  // namespace tsswarm::app
