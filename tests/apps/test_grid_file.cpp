// Grid files: parsing, errors, and the four Table 3.4 grids in
// experiments/grids/ against the thesis's table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/grid_file.hpp"

namespace tsswarm::app {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = TSSWARM_SOURCE_DIR;

std::string grid_error(const std::string& text) {
  try {
    parse_grid_text(text, "g.toml", "/tmp");
  } catch (const ExperimentError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(GridFile, ParsesPointsAndResolvesTheBaseAgainstTheGridFolder) {
  const GridSpec g = parse_grid_text(
      "base = \"../b.toml\"\nruns = 4\nseed = 9\n"
      "[[point]]\nname = \"a\"\nsetting = 2\nset = [\"swarm.robots=24\", \"arena.side_m = 1.27\"]\n"
      "[[point]]\nname = \"b\"\nruns = 2\n",
      "dir/grid.toml", "dir/sub");
  EXPECT_EQ(g.name, "grid");
  EXPECT_EQ(g.base, fs::path("dir/sub/../b.toml"));
  EXPECT_EQ(g.runs, 4u);
  EXPECT_EQ(g.seed, 9u);
  ASSERT_EQ(g.points.size(), 2u);
  EXPECT_EQ(g.points[0].name, "a");
  EXPECT_EQ(g.points[0].setting, 2);
  EXPECT_FALSE(g.points[0].runs.has_value());
  ASSERT_EQ(g.points[0].overrides.size(), 2u);
  EXPECT_EQ(g.points[0].overrides[0].key, "swarm.robots");
  EXPECT_EQ(g.points[0].overrides[0].value, "24");
  EXPECT_EQ(g.points[0].overrides[1].key, "arena.side_m");
  EXPECT_EQ(g.points[0].overrides[1].value, "1.27");
  EXPECT_EQ(g.points[0].overrides[0].option, "dir/grid.toml:7:8");  // where errors point
  EXPECT_EQ(g.points[1].runs, 2u);
  EXPECT_FALSE(g.points[1].setting.has_value());
  EXPECT_TRUE(g.points[1].overrides.empty());

  EXPECT_EQ(parse_grid_text("base = \"/abs/b.toml\"\nname = \"n\"\n[[point]]\nname = \"p\"\n", "g.toml", "x").base,
            fs::path("/abs/b.toml"));
}

TEST(GridFile, Errors) {
  EXPECT_NE(grid_error("[[point]]\nname = \"a\"\n").find("base: missing"), std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n").find("point: missing"), std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\nbogus = 1\n[[point]]\nname = \"a\"\n").find("g.toml:2:1: bogus: unknown key"),
            std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nset = []\n").find("point[0].name: missing"), std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a\"\n[[point]]\nname = \"a\"\n").find("used twice"),
            std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a/b\"\n").find("point[0].name"), std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a\"\nruns = 0\n").find("must be at least 1"),
            std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a\"\nset = [\"swarm.robots\"]\n").find("KEY=VALUE"),
            std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a\"\nset = \"swarm.robots=2\"\n").find("expected an array"),
            std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\n[[point]]\nname = \"a\"\nspeed = 3\n").find("point[0].speed: unknown key"),
            std::string::npos);
  EXPECT_NE(grid_error("base = 3\n[[point]]\nname = \"a\"\n").find("base: expected a string"), std::string::npos);
  EXPECT_NE(grid_error("base = \"b.toml\"\npoint = 3\n").find("array of tables"), std::string::npos);
  EXPECT_NE(grid_error("base = \n").find("invalid TOML"), std::string::npos);
  EXPECT_THROW(parse_grid_file("/nonexistent/grid.toml"), ExperimentError);
}

TEST(GridFile, PointExperimentAppliesTheOverridesToTheBase) {
  const GridSpec g = parse_grid_text(
      "base = \"random-walk.toml\"\n[[point]]\nname = \"a\"\nset = [\"swarm.robots=24\", \"duration_s=12\"]\n"
      "[[point]]\nname = \"bad\"\nset = [\"swarm.robots=0\"]\n"
      "[[point]]\nname = \"unknown\"\nset = [\"swarm.robotz=3\"]\n",
      "grid.toml", kSource / "experiments");
  const Experiment e = point_experiment(g, g.points[0]);
  EXPECT_EQ(e.world.robots, 24);
  EXPECT_DOUBLE_EQ(e.duration_s, 12.0);
  EXPECT_EQ(e.name, "random-walk");
  try {
    point_experiment(g, g.points[1]);
    FAIL() << "expected an ExperimentError";
  } catch (const ExperimentError& err) {
    EXPECT_NE(std::string(err.what()).find("grid.toml:7:8"), std::string::npos) << err.what();
  }
  EXPECT_THROW(point_experiment(g, g.points[2]), ExperimentError);
}

struct Setting {
  double side;
  std::array<int, 8> robots;  // -20 % ... +100 %
  double cap;
};
// Table 3.4 (../shared/spec/ts-swarm.md, Experiments).
constexpr std::array<Setting, 5> kMark1_3 = {{{0.90, {16, 18, 20, 24, 28, 32, 36, 40}, 2400},
                                              {1.27, {23, 25, 28, 34, 39, 45, 50, 56}, 3400},
                                              {1.80, {32, 36, 40, 48, 56, 64, 72, 80}, 4800},
                                              {2.55, {45, 51, 57, 68, 80, 91, 103, 114}, 6800},
                                              {3.60, {64, 72, 80, 96, 112, 128, 144, 160}, 9600}}};
constexpr std::array<Setting, 5> kMark1_4 = {{{0.66, {18, 20, 22, 26, 31, 35, 40, 44}, 100000},
                                              {0.93, {25, 28, 31, 37, 43, 50, 56, 62}, 100000},
                                              {1.32, {35, 40, 44, 53, 62, 70, 79, 88}, 100000},
                                              {1.87, {50, 56, 62, 74, 87, 99, 112, 124}, 100000},
                                              {2.64, {70, 79, 88, 106, 123, 141, 158, 176}, 100000}}};

// The point's experiment with the grid's overrides, applied to the demo file
// (the grids' own base files may not exist yet; the keys are the same).
Experiment on_demo(const GridPoint& p) {
  Experiment e = parse_experiment_file(kSource / "experiments" / "random-walk.toml");
  apply_overrides(e, p.overrides);
  validate_experiment(e);
  return e;
}

void check_grid(const std::string& file, const std::string& base, const std::array<Setting, 5>& table,
                bool robustness) {
  SCOPED_TRACE(file);
  const GridSpec g = parse_grid_file(kSource / "experiments" / "grids" / file);
  EXPECT_EQ(g.base.lexically_normal(), (kSource / "experiments" / base).lexically_normal());
  EXPECT_EQ(g.name + ".toml", file);
  EXPECT_EQ(g.runs, 30u);
  ASSERT_EQ(g.points.size(), robustness ? 40u : 5u);
  std::size_t k = 0;
  for (int s = 0; s < 5; ++s) {
    const auto& row = table[static_cast<std::size_t>(s)];
    for (int c = 0; c < 8; ++c) {
      if (!robustness && c != 2) continue;  // scalability: the default count only
      const GridPoint& p = g.points[k++];
      SCOPED_TRACE(p.name);
      EXPECT_EQ(p.setting, s);
      const Experiment e = on_demo(p);
      EXPECT_DOUBLE_EQ(e.world.arena.side_m, row.side);
      EXPECT_EQ(e.world.robots, row.robots[static_cast<std::size_t>(c)]);
      EXPECT_DOUBLE_EQ(e.duration_s, row.cap);
    }
  }
}

// Table 4.1 (../shared/spec/ts-swarm.md, Experiments): Mark II.
constexpr std::array<Setting, 5> kMark2_3 = {{{0.90, {20, 22, 25, 30, 35, 40, 45, 50}, 100000},
                                              {1.27, {28, 31, 35, 42, 49, 56, 63, 70}, 100000},
                                              {1.80, {40, 45, 50, 60, 70, 80, 90, 100}, 100000},
                                              {2.55, {56, 63, 70, 84, 98, 112, 126, 140}, 100000},
                                              {3.60, {80, 90, 100, 120, 140, 160, 180, 200}, 100000}}};
constexpr std::array<Setting, 5> kMark2_4 = {{{0.66, {22, 24, 27, 32, 38, 43, 49, 54}, 100000},
                                              {0.93, {30, 34, 38, 46, 53, 61, 68, 76}, 100000},
                                              {1.32, {43, 49, 54, 65, 76, 86, 97, 108}, 100000},
                                              {1.87, {61, 68, 76, 91, 106, 122, 137, 152}, 100000},
                                              {2.64, {86, 97, 108, 130, 151, 173, 194, 216}, 100000}}};

TEST(GridFile, Table41Grids) {
  check_grid("mark2-3-scalability.toml", "mark2-3.toml", kMark2_3, false);
  check_grid("mark2-3-robustness.toml", "mark2-3.toml", kMark2_3, true);
  check_grid("mark2-4-scalability.toml", "mark2-4.toml", kMark2_4, false);
  check_grid("mark2-4-robustness.toml", "mark2-4.toml", kMark2_4, true);
}

TEST(GridFile, Table34Grids) {
  check_grid("mark1-3-scalability.toml", "mark1-3.toml", kMark1_3, false);
  check_grid("mark1-3-robustness.toml", "mark1-3.toml", kMark1_3, true);
  check_grid("mark1-4-scalability.toml", "mark1-4.toml", kMark1_4, false);
  check_grid("mark1-4-robustness.toml", "mark1-4.toml", kMark1_4, true);
}

}  // namespace
}  // namespace tsswarm::app
