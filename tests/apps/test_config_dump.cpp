// The resolved configuration (printed by `tsswarm check`, echoed in the
// results), and that the docs and the example cover every key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsswarm/app/config_dump.hpp"
#include "tsswarm/app/config_keys.hpp"
#include "tsswarm/app/experiment_file.hpp"

namespace tsswarm::app {
namespace {

const std::filesystem::path kSource = TSSWARM_SOURCE_DIR;

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ConfigDump, ResolvedTomlIsAnExperimentFileWithTheSameValues) {
  Experiment e = parse_experiment_text(
      "name = \"dump\"\nduration_s = 7\ntam_colours = [\"white\", \"cyan\"]\n"
      "[arena]\nsides = 5\nside_m = 1.25\ntams = 2\n[swarm]\nrobots = 9\nseed = 123\n"
      "[rab]\nrealistic_range_noise = true\n[controller]\nled = \"magenta\"\n"
      "[[ground.patch]]\nx_m = 0.1\nradius_m = 0.2\nreflectance = 0.3\n",
      "a.toml");
  const std::string text = resolved_config_toml(e);
  const Experiment again = parse_experiment_text(text, "resolved.toml");
  EXPECT_EQ(config_json(again), config_json(e)) << text;
  EXPECT_EQ(again.world.ground.patches.size(), 1u);
  EXPECT_NO_THROW(validate_experiment(again));
}

// Seeds above TOML's integer range (2^63 - 1): half of a batch's derived
// seeds. They are written as decimal strings and read back exactly.
TEST(ConfigDump, SeedAboveTomlIntegerRangeRoundTrips) {
  const Experiment e = parse_experiment_text("[swarm]\nseed = \"9977752331369882244\"\n", "big.toml");
  EXPECT_EQ(e.world.seed, 9977752331369882244ull);
  const std::string text = resolved_config_toml(e);
  const Experiment again = parse_experiment_text(text, "resolved.toml");
  EXPECT_EQ(again.world.seed, 9977752331369882244ull) << text;
  EXPECT_EQ(config_json(again), config_json(e));
}

TEST(ConfigDump, DefaultsRoundTrip) {
  const Experiment e = parse_experiment_text("", "empty.toml");
  const Experiment again = parse_experiment_text(resolved_config_toml(e), "resolved.toml");
  EXPECT_EQ(config_json(again), config_json(e));
}

TEST(ConfigDump, JsonHasEveryKey) {
  const Experiment e = parse_experiment_text("[swarm]\nseed = 5\n", "a.toml");
  const auto j = config_json(e);
  for (const auto& spec : config_keys()) {
    const std::string key(spec.key);
    const auto dot = key.find('.');
    if (dot == std::string::npos) EXPECT_TRUE(j.contains(key)) << key;
    else EXPECT_TRUE(j[key.substr(0, dot)].contains(key.substr(dot + 1))) << key;
  }
  EXPECT_EQ(j["swarm"]["seed"], 5);
  EXPECT_EQ(j["controller"]["led"], "green");
  EXPECT_TRUE(j["ground"]["patch"].is_array());
}

TEST(ConfigDump, DocsDescribeEveryKey) {
  const std::string doc = read(kSource / "docs/experiment-file.md");
  ASSERT_FALSE(doc.empty());
  const auto quoted = [](std::string_view open, std::string_view key, std::string_view close) {
    std::string s(open);
    s += key;
    s += close;
    return s;
  };
  for (const auto& spec : config_keys())
    EXPECT_NE(doc.find(quoted("`", spec.key, "`")), std::string::npos) << spec.key;
  for (const auto k : patch_keys()) EXPECT_NE(doc.find(quoted("`ground.patch.", k, "`")), std::string::npos) << k;
  for (const auto t : config_tables()) EXPECT_NE(doc.find(quoted("[", t, "]")), std::string::npos) << t;
}

TEST(ConfigDump, ExampleSetsEveryKey) {
  const Experiment e = parse_experiment_file(kSource / "experiments/random-walk.toml");
  for (const auto& spec : config_keys()) EXPECT_TRUE(e.origins.contains(std::string(spec.key))) << spec.key;
}

}  // namespace
}  // namespace tsswarm::app
