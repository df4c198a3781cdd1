// A small grid over a copy of the demo experiment: one resumable batch per
// point, --only, --runs, the per-point records and the summary table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsswarm/app/grid_file.hpp"

namespace tsswarm::app {
namespace {

namespace fs = std::filesystem;

class Grid : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tsswarm-grid-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "experiments" / "grids");
    fs::copy_file(fs::path(TSSWARM_SOURCE_DIR) / "experiments" / "random-walk.toml",
                  dir_ / "experiments" / "random-walk.toml");
    std::ofstream(dir_ / "experiments" / "grids" / "small.toml")
        << "# base is relative to this file\n"
           "base = \"../random-walk.toml\"\nruns = 2\nseed = 5\n"
           "[[point]]\nname = \"s0-n4\"\nsetting = 0\nset = [\"swarm.robots=4\", \"duration_s=1\"]\n"
           "[[point]]\nname = \"s1-n6\"\nsetting = 1\nruns = 3\n"
           "set = [\"arena.side_m=1.27\", \"swarm.robots=6\", \"duration_s=1.5\"]\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  GridSpec spec() const { return parse_grid_file(dir_ / "experiments" / "grids" / "small.toml"); }
  GridOptions options() const {
    GridOptions o;
    o.out_dir = dir_ / "results";
    o.jobs = 2;
    return o;
  }
  fs::path dir_;
};

TEST_F(Grid, RunsABatchPerPoint) {
  const GridSpec g = spec();
  EXPECT_EQ(g.name, "small");
  std::vector<std::string> seen;
  GridOptions o = options();
  o.on_point = [&](const GridPointResult& r, const BatchOutcome& out) {
    seen.push_back(r.name);
    EXPECT_EQ(r.summary.runs, out.records.size());
  };
  const auto results = run_grid(g, o);
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(seen, (std::vector<std::string>{"s0-n4", "s1-n6"}));

  EXPECT_EQ(results[0].name, "s0-n4");
  EXPECT_EQ(results[0].setting, 0);
  EXPECT_EQ(results[0].robots, 4);
  EXPECT_DOUBLE_EQ(results[0].arena_side_m, 0.9);
  EXPECT_EQ(results[0].summary.runs, 2u);
  EXPECT_EQ(results[0].results, dir_ / "results" / "s0-n4.jsonl");
  EXPECT_EQ(results[1].summary.runs, 3u);  // the point's own runs
  EXPECT_DOUBLE_EQ(results[1].arena_side_m, 1.27);

  // Each record carries its point, setting, robots and arena side.
  const auto c = read_results_file(dir_ / "results" / "s1-n6.jsonl");
  ASSERT_EQ(c.records.size(), 3u);
  for (const auto& r : c.records) {
    EXPECT_EQ(r.point, "s1-n6");
    EXPECT_EQ(r.setting, 1);
    EXPECT_EQ(r.robots, 6);
    EXPECT_DOUBLE_EQ(r.arena_side_m, 1.27);
    EXPECT_DOUBLE_EQ(r.simulated_time_s, 1.5);
    EXPECT_EQ(r.seed, run_seed(5, r.run));
  }
  ASSERT_TRUE(c.header.has_value());
  EXPECT_EQ((*c.header)["point"], "s1-n6");
  EXPECT_EQ((*c.header)["setting"], 1);

  std::ostringstream table;
  print_grid_table(table, results);
  EXPECT_NE(table.str().find("point"), std::string::npos);
  EXPECT_NE(table.str().find("s1-n6"), std::string::npos);
  EXPECT_NE(grid_point_line(results[1]).find("s1-n6: setting 1, 6 robots, side 1.270 m, cap 2 s: 3 runs, 0 successes"),
            std::string::npos)
      << grid_point_line(results[1]);

  // Run again: everything is already there.
  std::ostringstream progress;
  o = options();
  o.progress = &progress;
  const auto again = run_grid(g, o);
  EXPECT_EQ(again[1].summary.runs, 3u);
  EXPECT_EQ(progress.str().find("runs to do"), std::string::npos) << progress.str();
}

TEST_F(Grid, OnlyAndRunsOverride) {
  GridOptions o = options();
  o.only = {"s1-n6"};
  o.runs = 1;
  const auto results = run_grid(spec(), o);
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].name, "s1-n6");
  EXPECT_EQ(results[0].summary.runs, 1u);
  EXPECT_FALSE(fs::exists(dir_ / "results" / "s0-n4.jsonl"));

  o.only = {"nope"};
  try {
    run_grid(spec(), o);
    FAIL() << "expected an ExperimentError";
  } catch (const ExperimentError& e) {
    EXPECT_NE(std::string(e.what()).find("no such point (points: s0-n4, s1-n6)"), std::string::npos) << e.what();
  }
}

TEST_F(Grid, ChangedPointIsRefusedNamingTheKey) {
  GridOptions o = options();
  o.only = {"s0-n4"};
  run_grid(spec(), o);
  std::ofstream(dir_ / "experiments" / "grids" / "small.toml")
      << "base = \"../random-walk.toml\"\nruns = 2\nseed = 5\n"
         "[[point]]\nname = \"s0-n4\"\nsetting = 0\nset = [\"swarm.robots=5\", \"duration_s=1\"]\n";
  try {
    run_grid(spec(), o);
    FAIL() << "expected a BatchError";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("config.swarm.robots is 4 in the file, 5 here"), std::string::npos)
        << e.what();
  }
}

TEST_F(Grid, EveryPointIsCheckedBeforeAnyRuns) {
  std::ofstream(dir_ / "experiments" / "grids" / "small.toml")
      << "base = \"../random-walk.toml\"\n"
         "[[point]]\nname = \"ok\"\nset = [\"duration_s=1\"]\n"
         "[[point]]\nname = \"bad\"\nset = [\"swarm.robots=0\"]\n";
  EXPECT_THROW(run_grid(spec(), options()), ExperimentError);
  EXPECT_FALSE(fs::exists(dir_ / "results" / "ok.jsonl"));
}

}  // namespace
}  // namespace tsswarm::app
