// The TAM experiment's keys: [experiment] (variant, task_duration_s,
// target_sequences), controller.type = "mark1", the checks that tie them to
// the TAMs, and the Mark I experiment files.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tsswarm/app/config_dump.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/overrides.hpp"

namespace tsswarm::app {
namespace {

const std::filesystem::path kSource = TSSWARM_SOURCE_DIR;

Experiment parse(const std::string& text) { return parse_experiment_text(text, "test.toml"); }

ExperimentError error_of(const std::string& text) {
  try {
    const Experiment e = parse(text);
    validate_experiment(e);
    (void)build_world(e);
  } catch (const ExperimentError& err) {
    return err;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ExperimentError("", "", "");
}

// The error is at `line` of test.toml (0: at the file, no line), names `key`
// and says `words`.
void expect_error(const std::string& text, const std::string& key, int line, const std::string& words) {
  SCOPED_TRACE(text);
  const ExperimentError err = error_of(text);
  const std::string what = err.what();
  EXPECT_EQ(err.key(), key) << what;
  EXPECT_EQ(err.line(), line) << what;
  EXPECT_NE(what.find(words), std::string::npos) << what;
  EXPECT_EQ(what.rfind("test.toml", 0), 0u) << what;
}

const std::string kMark1 = "[controller]\ntype = \"mark1\"\n[experiment]\nvariant = \"mark1\"\n";

TEST(ExperimentKeys, Defaults) {
  const Experiment e = parse("");
  EXPECT_EQ(e.experiment_variant, "none");
  EXPECT_EQ(e.sequencing.task_duration_s, 2.0);
  EXPECT_EQ(e.sequencing.target_sequences, 10);
  EXPECT_EQ(e.controller_type, "random_walk");
  EXPECT_EQ(tam_count(e), 3);
  EXPECT_NO_THROW(validate_experiment(e));
}

TEST(ExperimentKeys, Mark1Parses) {
  const Experiment e = parse(kMark1 + "task_duration_s = 3.5\ntarget_sequences = 4\n");
  EXPECT_EQ(e.controller_type, "mark1");
  EXPECT_EQ(e.experiment_variant, "mark1");
  EXPECT_EQ(e.sequencing.task_duration_s, 3.5);
  EXPECT_EQ(e.sequencing.target_sequences, 4);
  EXPECT_EQ(e.origins.at("experiment.variant"), "test.toml:4:11");
  EXPECT_NO_THROW(validate_experiment(e));
}

TEST(ExperimentKeys, AMark1ExperimentWithRandomWalkersIsFine) {
  EXPECT_NO_THROW(validate_experiment(parse("[experiment]\nvariant = \"mark1\"\n")));
}

TEST(ExperimentKeys, TamCountResolvesMinusOne) {
  EXPECT_EQ(tam_count(parse("[arena]\nsides = 8\n")), 4);
  EXPECT_EQ(tam_count(parse("[arena]\nsides = 8\ntams = 3\n")), 3);
}

TEST(ExperimentKeys, BadValuesAreLocated) {
  expect_error("[experiment]\nvariant = \"mark3\"\n", "experiment.variant", 2, "unknown experiment variant \"mark3\"");
  expect_error("[experiment]\nvariant = 1\n", "experiment.variant", 2, "expected a string");
  expect_error("[experiment]\ntask_duration_s = 0\n", "experiment.task_duration_s", 2, "greater than 0");
  expect_error("[experiment]\ntask_duration_s = -2\n", "experiment.task_duration_s", 2, "greater than 0");
  expect_error("[experiment]\ntask_duration_s = \"2\"\n", "experiment.task_duration_s", 2, "expected a number");
  expect_error("[experiment]\ntarget_sequences = 0\n", "experiment.target_sequences", 2, "between 1 and");
  expect_error("[experiment]\ntarget_sequences = 2.5\n", "experiment.target_sequences", 2, "expected an integer");
  expect_error("[experiment]\ntarget_sequence = 3\n", "experiment.target_sequence", 2, "did you mean 'target_sequences'");
  expect_error("[controller]\ntype = \"mark3\"\n", "controller.type", 2, "\"mark1\", \"mark2\"");
  expect_error("[experment]\n", "experment", 1, "did you mean 'experiment'");
}

TEST(ExperimentKeys, TheMark1ControllerNeedsTheMark1Experiment) {
  expect_error("[controller]\ntype = \"mark1\"\n", "controller.type", 2, "needs experiment.variant = \"mark1\"");
  expect_error("[controller]\ntype = \"mark1\"\n[experiment]\nvariant = \"none\"\n", "controller.type", 2,
               "experiment.variant is \"none\"");
}

TEST(ExperimentKeys, TheMark2ControllerNeedsTheMark2Experiment) {
  expect_error("[controller]\ntype = \"mark2\"\n[experiment]\nvariant = \"mark1\"\n", "controller.type", 2,
               "needs experiment.variant = \"mark2\"");
  EXPECT_NO_THROW(validate_experiment(parse("[controller]\ntype = \"mark2\"\n[experiment]\nvariant = \"mark2\"\n")));
}

TEST(ExperimentKeys, Mark2NeedsThreeOrFourTams) {
  const std::string mk2 = "[controller]\ntype = \"mark2\"\n[experiment]\nvariant = \"mark2\"\n";
  expect_error(mk2 + "[arena]\nsides = 10\ntams = 5\n", "arena.tams", 7, "3 or 4 tasks");
  expect_error(mk2 + "[arena]\ntams = 2\n", "arena.tams", 6, "3 or 4 tasks");
  EXPECT_NO_THROW(validate_experiment(parse(mk2 + "[arena]\nsides = 8\ntams = 4\n")));
}

TEST(ExperimentKeys, Mark1NeedsThreeToFiveTams) {
  expect_error(kMark1 + "[arena]\ntams = 2\n", "arena.tams", 6, "3 to 7 tasks, one per TAM; got 2 TAMs");
  expect_error(kMark1 + "[arena]\nsides = 4\n", "arena.tams", 0, "got 2 TAMs (-1 = sides / 2)");
  expect_error(kMark1 + "[arena]\nsides = 5\n", "arena.tams", 0, "the file does not set it");
  expect_error(kMark1 + "[arena]\nsides = 16\nside_m = 0.5\ntams = 8\n", "arena.tams", 8, "3 to 7 tasks");
  // 6 and 7 would need task colours the robots cannot tell apart from roles.
  expect_error(kMark1 + "[arena]\nsides = 12\nside_m = 0.5\ntams = 6\n", "arena.tams", 8,
               "only 5 (red, green, blue, orange, white)");
  for (const int m : {3, 4, 5}) {
    SCOPED_TRACE(m);
    const Experiment e = parse(kMark1 + "[arena]\nsides = 10\nside_m = 0.6\ntams = " + std::to_string(m) + "\n");
    EXPECT_NO_THROW(validate_experiment(e));
  }
}

TEST(ExperimentKeys, Mark1DrawsTheTamColoursItself) {
  expect_error("tam_colours = [\"red\", \"green\", \"blue\"]\n" + kMark1, "tam_colours", 1,
               "draws the TAMs' colours from the seed");
}

TEST(ExperimentKeys, OverridesSetTheNewKeys) {
  Experiment e = parse("");
  const std::vector<Override> ov = {parse_set("experiment.variant=mark1"), parse_set("controller.type=mark1"),
                                    parse_set("experiment.target_sequences=3")};
  apply_overrides(e, ov);
  EXPECT_EQ(e.experiment_variant, "mark1");
  EXPECT_EQ(e.controller_type, "mark1");
  EXPECT_EQ(e.sequencing.target_sequences, 3);
  EXPECT_NO_THROW(validate_experiment(e));

  const std::vector<Override> bad = {parse_set("experiment.target_sequences=0")};
  try {
    apply_overrides(e, bad);
    ADD_FAILURE() << "no error";
  } catch (const ExperimentError& err) {
    EXPECT_EQ(err.where(), "--set experiment.target_sequences=0");
    EXPECT_EQ(err.key(), "experiment.target_sequences");
  }
  // A combination made invalid on the command line is located at the option.
  Experiment f = parse(kMark1);
  const std::vector<Override> tams = {parse_set("arena.tams=2")};
  apply_overrides(f, tams);
  try {
    validate_experiment(f);
    ADD_FAILURE() << "no error";
  } catch (const ExperimentError& err) {
    EXPECT_EQ(err.where(), "--set arena.tams=2");
    EXPECT_EQ(err.key(), "arena.tams");
  }
}

TEST(ExperimentKeys, ResolvedConfigKeepsTheExperiment) {
  const Experiment e = parse(kMark1 + "task_duration_s = 1.5\ntarget_sequences = 7\n");
  const Experiment again = parse_experiment_text(resolved_config_toml(e), "resolved.toml");
  EXPECT_EQ(config_json(again), config_json(e));
  const auto j = config_json(e);
  EXPECT_EQ(j["experiment"]["variant"], "mark1");
  EXPECT_EQ(j["experiment"]["task_duration_s"], 1.5);
  EXPECT_EQ(j["experiment"]["target_sequences"], 7);
  EXPECT_EQ(j["controller"]["type"], "mark1");
}

void expect_realistic_sensors(const Experiment& e) {
  EXPECT_TRUE(e.world.rab.realistic_range_noise);
  EXPECT_GT(e.world.rab.bearing_noise_stddev_rad, 0.0);
  EXPECT_EQ(e.world.rab.loss_probability, 0.05);
  EXPECT_EQ(e.world.rab.max_packets, 10);
  EXPECT_GT(e.world.camera.distance_noise_stddev_cm, 0.0);
  EXPECT_GT(e.world.camera.angle_noise_stddev_rad, 0.0);
  EXPECT_GT(e.world.camera.miss_probability, 0.0);
  EXPECT_LT(e.world.camera.miss_probability, 0.2);
}

TEST(ExperimentKeys, Mark1ThreeIsTheThesisDefault) {
  const Experiment e = parse_experiment_file(kSource / "experiments/mark1-3.toml");
  EXPECT_EQ(e.name, "mark1-3");
  EXPECT_EQ(e.world.arena.sides, 6);
  EXPECT_EQ(e.world.arena.side_m, 0.9);
  EXPECT_EQ(tam_count(e), 3);
  EXPECT_EQ(e.world.robots, 20);
  EXPECT_EQ(e.duration_s, 2400.0);
  EXPECT_EQ(e.controller_type, "mark1");
  EXPECT_EQ(e.experiment_variant, "mark1");
  EXPECT_EQ(e.sequencing.target_sequences, 10);
  EXPECT_EQ(e.sequencing.task_duration_s, 2.0);
  EXPECT_TRUE(e.world.tam_colours.empty());
  expect_realistic_sensors(e);
  EXPECT_NO_THROW(validate_experiment(e));
  EXPECT_EQ(build_world(e)->tam_count(), 3);
}

TEST(ExperimentKeys, Mark1FourIsTheThesisDefault) {
  const Experiment e = parse_experiment_file(kSource / "experiments/mark1-4.toml");
  EXPECT_EQ(e.name, "mark1-4");
  EXPECT_EQ(e.world.arena.sides, 8);
  EXPECT_EQ(e.world.arena.side_m, 0.66);
  EXPECT_EQ(tam_count(e), 4);
  EXPECT_EQ(e.world.robots, 22);
  EXPECT_EQ(e.duration_s, 100000.0);
  EXPECT_EQ(e.controller_type, "mark1");
  EXPECT_EQ(e.experiment_variant, "mark1");
  expect_realistic_sensors(e);
  EXPECT_NO_THROW(validate_experiment(e));
  EXPECT_EQ(build_world(e)->tam_count(), 4);
}

}  // namespace
}  // namespace tsswarm::app
