// The coordinator's results are in the format of simulated runs: the
// "task_sequencing" block has exactly the keys apps/tsswarm writes, and the
// JSON-lines record is read back by tsswarm's own batch-file reader.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "support/fake_rig.hpp"
#include "tsswarm/app/batch.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/coordinator/results.hpp"

namespace tsswarm::coordinator::test {
namespace {

std::set<std::string> keys(const nlohmann::json& j) {
  std::set<std::string> out;
  for (const auto& [k, v] : j.items()) out.insert(k);
  return out;
}

// experiment.type = "mark2": the same coordinator runs the Mark II
// experiment: DONE after each of the first m - 1 tasks of an attempt, the
// verdict only after the m-th (the robot's count byte tells the booth).
TEST(CoordResultsFormat, Mark2ExperimentGivesTheVerdictAfterAWholeSequence) {
  Config cfg = test_config(test_dir());
  cfg.type = "mark2";
  Rig rig(cfg);
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  ASSERT_EQ(hidden.size(), 3u);
  // A wrong order first: the verdict comes only with the third task.
  EXPECT_EQ(rig.do_task(hidden[1], 5, 0), TAM_ROBOT_DONE);
  EXPECT_EQ(rig.do_task(hidden[0], 5, 1), TAM_ROBOT_DONE);
  EXPECT_EQ(rig.do_task(hidden[2], 5, 2), TAM_ROBOT_WRONG);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(rig.do_task(hidden[static_cast<std::size_t>(i)], 5, i), i < 2 ? TAM_ROBOT_DONE : TAM_ROBOT_RIGHT);
  const auto ts = rig.c->results()["task_sequencing"];
  EXPECT_EQ(ts["variant"], "mark2");
  EXPECT_EQ(ts["sequences"], 1);
  EXPECT_EQ(ts["tasks_wrong"], 1);
}

TEST(CoordResultsFormat, TheTaskSequencingBlockHasTheKeysOfSimulatedRuns) {
  Rig rig(test_config(test_dir()));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  const auto hidden = rig.c->experiment().record().hidden_tams;
  for (int s = 0; s < 2; ++s)
    for (const int k : hidden) ASSERT_EQ(rig.do_task(k, 5), TAM_ROBOT_RIGHT);
  const auto ours = rig.c->results()["task_sequencing"];
  app::TaskSequencingReport sim;
  sim.variant = "mark1";
  EXPECT_EQ(keys(ours), keys(app::task_sequencing_json(sim)));
  EXPECT_EQ(ours["hidden_sequence"].size(), 3u);

  const auto contents = app::read_results_file(rig.cfg.batch_results);
  EXPECT_TRUE(contents.warnings.empty());
  ASSERT_TRUE(contents.header.has_value());
  ASSERT_EQ(contents.records.size(), 1u);
  const auto& r = contents.records[0];
  EXPECT_EQ(r.run, 0u);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_TRUE(r.success);
  ASSERT_TRUE(r.time_to_1_s.has_value());
  EXPECT_DOUBLE_EQ(*r.time_to_1_s, ours["time_to_1_s"].get<double>());
  EXPECT_EQ(r.variant, std::optional<std::string>("mark1"));

  // A second lab run goes into the same file as run 1.
  EXPECT_EQ(append_batch_record(rig.cfg.batch_results, rig.cfg, rig.c->results()), 1);
  EXPECT_EQ(app::read_results_file(rig.cfg.batch_results).records.size(), 2u);
}

TEST(CoordResultsFormat, AFileOfAnotherFormatIsRefused) {
  const auto dir = test_dir();
  const auto path = dir / "other.jsonl";
  {
    std::ofstream out(path);
    out << "{\"kind\":\"header\",\"format\":\"something-else\"}\n";
  }
  Config c = test_config(dir);
  const nlohmann::json results = {{"seed", 1}, {"experiment_time_s", 1.0}, {"wall_time_s", 1.0}, {"task_sequencing", {}}};
  try {
    append_batch_record(path, c, results);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ": not a tsswarm batch results file");
  }
}

}  // namespace
}  // namespace tsswarm::coordinator::test
