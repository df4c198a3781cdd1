// Short mark1 runs through run_experiment: the "task_sequencing" block of
// the results and the summary. The runs are far too short for any robot to
// complete a sequence, whatever the Mark I controller does.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/app/runner.hpp"
#include "tsswarm/experiment/task_draw.hpp"

namespace tsswarm::app {
namespace {

const std::filesystem::path kSource = TSSWARM_SOURCE_DIR;

Experiment short_mark1(std::uint64_t seed, double duration_s = 5.0) {
  Experiment e = parse_experiment_file(kSource / "experiments/mark1-3.toml");
  e.duration_s = duration_s;
  e.world.seed = seed;
  e.output.quiet = true;
  return e;
}

RunOutcome run(const Experiment& e) {
  std::ostringstream progress;
  return run_experiment(e, progress, false, {.write_outputs = false, .on_step = {}});
}

TEST(RunMark1, ResultsHaveTheTaskSequencingBlock) {
  const RunOutcome out = run(short_mark1(3));
  const auto& j = out.results;
  EXPECT_EQ(j["steps"], 50);  // nobody performs a task: the run lasts the cap
  ASSERT_TRUE(j.contains("task_sequencing"));
  const auto& ts = j["task_sequencing"];
  EXPECT_EQ(ts["variant"], "mark1");
  EXPECT_EQ(ts["m"], 3);
  EXPECT_EQ(ts["sequences"], 0);
  EXPECT_TRUE(ts["sequence_times_s"].is_array());
  EXPECT_TRUE(ts["sequence_times_s"].empty());
  for (const char* k : {"time_to_1_s", "time_to_5_s", "time_to_10_s", "chain_complete_s"})
    EXPECT_TRUE(ts[k].is_null()) << k;
  // The chain monitor: in 5 s no robot has even found a task.
  EXPECT_EQ(ts["chain_members"], 0);
  ASSERT_TRUE(ts["failure_cause"].is_string());
  EXPECT_EQ(ts["failure_cause"], "no chain: only 0 of 3 tasks have a guardian");
  ASSERT_TRUE(ts["invariants"].is_object());
  EXPECT_EQ(ts["invariants"]["steps_checked"], 50);
  EXPECT_EQ(ts["invariants"]["ok"], true);
  EXPECT_EQ(ts["success"], false);
  EXPECT_EQ(ts["target_sequences"], 10);
  EXPECT_EQ(ts["task_duration_s"], 2.0);
  // (No task counts are checked: whatever the controller does in 5 s, it
  // cannot complete a sequence of three tasks of 2 s each.)
  for (const char* k : {"tasks_right", "tasks_wrong", "tasks_abandoned"}) EXPECT_GE(ts[k].get<int>(), 0) << k;

  // The hidden sequence is a permutation of the colours the TAMs show, which
  // are red, green and blue in some order.
  std::vector<std::string> hidden, shown;
  for (const auto& c : ts["hidden_sequence"]) hidden.push_back(c.get<std::string>());
  for (const auto& t : j["tams"]) shown.push_back(t["colour"].get<std::string>());
  ASSERT_EQ(hidden.size(), 3u);
  std::sort(hidden.begin(), hidden.end());
  std::sort(shown.begin(), shown.end());
  EXPECT_EQ(hidden, shown);
  EXPECT_EQ(shown, (std::vector<std::string>{"blue", "green", "red"}));

  ASSERT_TRUE(out.task_sequencing);
  EXPECT_EQ(task_sequencing_json(*out.task_sequencing), ts);
}

TEST(RunMark1, TheSeedDrawsTheSequenceAndTheColours) {
  for (const std::uint64_t seed : {1u, 2u, 9u}) {
    const RunOutcome out = run(short_mark1(seed, 0.5));
    const experiment::TaskDraw d = experiment::draw_tasks(seed, 3);
    const auto& ts = out.results["task_sequencing"];
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(d.sequence[static_cast<std::size_t>(i)]);
      EXPECT_EQ(ts["hidden_sequence"][static_cast<std::size_t>(i)], std::string(hal::colour_name(d.tam_colours[k])));
    }
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(out.results["tams"][k]["colour"], std::string(hal::colour_name(d.tam_colours[k])));
  }
}

TEST(RunMark1, SummaryShowsTheSequencing) {
  const RunOutcome out = run(short_mark1(4, 1.0));
  std::ostringstream s;
  print_summary(s, out.results);
  const std::string text = s.str();
  EXPECT_NE(text.find("task sequencing (mark1, m = 3): hidden sequence "), std::string::npos) << text;
  EXPECT_NE(text.find("0 of 10 correct sequences (target not reached); 1st n/a, 5th n/a, 10th n/a"),
            std::string::npos)
      << text;
  const auto& hidden = out.results["task_sequencing"]["hidden_sequence"];
  const std::string order = hidden[0].get<std::string>() + " -> " + hidden[1].get<std::string>() + " -> " +
                            hidden[2].get<std::string>();
  EXPECT_NE(text.find(order), std::string::npos) << text;
}

TEST(RunMark1, ARunWithoutATamExperimentHasNoBlock) {
  Experiment e = parse_experiment_text("duration_s = 1\n[swarm]\nrobots = 3\n", "plain.toml");
  e.output.quiet = true;
  const RunOutcome out = run(e);
  EXPECT_FALSE(out.results.contains("task_sequencing"));
  EXPECT_FALSE(out.task_sequencing);
  std::ostringstream s;
  print_summary(s, out.results);
  EXPECT_EQ(s.str().find("task sequencing"), std::string::npos);
}

TEST(RunMark1, TimesToTheNthSequence) {
  TaskSequencingReport r;
  r.sequence_times_s = {10, 20, 30, 40, 50, 60};
  EXPECT_EQ(r.time_to(1), 10.0);
  EXPECT_EQ(r.time_to(5), 50.0);
  EXPECT_FALSE(r.time_to(10));
  EXPECT_FALSE(r.time_to(0));
  r.chain_members = 7;
  r.failure_cause = "chain broken";
  const auto j = task_sequencing_json(r);
  EXPECT_EQ(j["sequences"], 6);
  EXPECT_EQ(j["time_to_5_s"], 50.0);
  EXPECT_TRUE(j["time_to_10_s"].is_null());
  EXPECT_EQ(j["chain_members"], 7);
  EXPECT_EQ(j["failure_cause"], "chain broken");
  EXPECT_TRUE(j["chain_complete_s"].is_null());
}

}  // namespace
}  // namespace tsswarm::app
