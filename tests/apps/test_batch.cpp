// Batches of tiny random-walk runs through the library: seeds, determinism
// whatever the number of jobs, resuming, refusing another batch's file,
// interruption.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsswarm/app/batch.hpp"
#include "tsswarm/app/batch_summary.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/runner.hpp"

namespace tsswarm::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Batch : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tsswarm-batch-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Experiment tiny(double duration_s = 2) const {
    Experiment e = parse_experiment_text("name = \"tiny\"\nduration_s = " + std::to_string(duration_s) +
                                             "\n[swarm]\nrobots = 5\nseed = 3\n",
                                         "tiny.toml");
    e.output.quiet = true;
    e.output.dir = dir_ / "out";
    return e;
  }
  BatchOptions options(std::uint64_t runs, unsigned jobs, const std::string& file, std::uint64_t seed = 11) const {
    BatchOptions o;
    o.runs = runs;
    o.seed = seed;
    o.jobs = jobs;
    o.results = dir_ / file;
    return o;
  }
  static std::vector<std::string> lines(const fs::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // Records without their wall time, which is the one field that may differ.
  static std::vector<RunRecord> timeless(std::vector<RunRecord> rs) {
    for (auto& r : rs) r.wall_time_s = 0;
    return rs;
  }

  fs::path dir_;
};

TEST_F(Batch, OneRecordPerRunWithDerivedSeeds) {
  const Experiment e = tiny();
  const BatchOutcome out = run_batch(e, options(4, 2, "b.jsonl"));
  EXPECT_FALSE(out.interrupted);
  EXPECT_EQ(out.ran, 4u);
  EXPECT_EQ(out.reused, 0u);
  ASSERT_EQ(out.records.size(), 4u);
  for (std::uint64_t i = 0; i < 4; ++i) {
    const RunRecord& r = out.records[i];
    EXPECT_EQ(r.run, i);
    EXPECT_EQ(r.seed, run_seed(11, i));
    EXPECT_EQ(r.robots, 5);
    EXPECT_DOUBLE_EQ(r.arena_side_m, 0.9);
    EXPECT_DOUBLE_EQ(r.simulated_time_s, 2.0);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.failure_cause, std::string(kNoTaskSequencing));
    EXPECT_EQ(r.state_hash.size(), 18u);
  }
  // Run i is exactly the experiment with seed derive_seed(S, i).
  std::ostringstream sink;
  RunOptions quiet_run;
  quiet_run.write_outputs = false;
  const RunOutcome single = run_experiment(run_experiment_for(e, 11, 2), sink, false, quiet_run);
  EXPECT_EQ(single.results["state_hash"], out.records[2].state_hash);
  EXPECT_NE(out.records[0].state_hash, out.records[1].state_hash);
  // Nothing but the results file is written (no per-run JSON or PNG).
  EXPECT_FALSE(fs::exists(dir_ / "out"));

  const auto l = lines(dir_ / "b.jsonl");
  ASSERT_EQ(l.size(), 5u);
  const json header = json::parse(l[0]);
  EXPECT_EQ(header["kind"], "header");
  EXPECT_EQ(header["batch_seed"], 11);
  EXPECT_EQ(header["config"]["swarm"]["robots"], 5);
  EXPECT_FALSE(header["config"]["swarm"].contains("seed"));
  for (std::size_t i = 1; i < l.size(); ++i) EXPECT_EQ(json::parse(l[i])["kind"], "run");
}

TEST_F(Batch, SameRecordsWhateverTheJobs) {
  const Experiment e = tiny();
  const BatchOutcome one = run_batch(e, options(5, 1, "j1.jsonl"));
  const BatchOutcome two = run_batch(e, options(5, 2, "j2.jsonl"));
  const BatchOutcome many = run_batch(e, options(5, 5, "j5.jsonl"));
  EXPECT_EQ(timeless(one.records), timeless(two.records));
  EXPECT_EQ(timeless(one.records), timeless(many.records));
  // And the file holds the same records (in whatever order they finished).
  auto from_file = read_results_file(dir_ / "j2.jsonl").records;
  std::sort(from_file.begin(), from_file.end(), [](const auto& a, const auto& b) { return a.run < b.run; });
  EXPECT_EQ(from_file, two.records);
  // Another batch seed gives other runs.
  const BatchOutcome other = run_batch(e, options(5, 2, "s12.jsonl", 12));
  EXPECT_NE(other.records[0].state_hash, one.records[0].state_hash);
}

TEST_F(Batch, ResumeSkipsRecordedRunsAndExtends) {
  const Experiment e = tiny();
  const BatchOutcome first = run_batch(e, options(3, 2, "r.jsonl"));
  EXPECT_EQ(first.ran, 3u);
  const BatchOutcome again = run_batch(e, options(3, 2, "r.jsonl"));
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.reused, 3u);
  EXPECT_EQ(again.records, first.records);
  EXPECT_EQ(lines(dir_ / "r.jsonl").size(), 4u);

  const BatchOutcome more = run_batch(e, options(5, 2, "r.jsonl"));
  EXPECT_EQ(more.ran, 2u);
  EXPECT_EQ(more.reused, 3u);
  ASSERT_EQ(more.records.size(), 5u);
  const BatchOutcome fresh = run_batch(e, options(5, 1, "fresh.jsonl"));
  EXPECT_EQ(timeless(more.records), timeless(fresh.records));
  EXPECT_EQ(lines(dir_ / "r.jsonl").size(), 6u);  // one header, five runs

  // A smaller K uses the first K runs and leaves the rest in the file.
  const BatchOutcome fewer = run_batch(e, options(2, 1, "r.jsonl"));
  EXPECT_EQ(fewer.ran, 0u);
  ASSERT_EQ(fewer.records.size(), 2u);
  EXPECT_EQ(fewer.warnings.size(), 1u);
  EXPECT_EQ(lines(dir_ / "r.jsonl").size(), 6u);
}

TEST_F(Batch, TruncatedLastLineIsDroppedAndItsRunRedone) {
  const Experiment e = tiny();
  run_batch(e, options(3, 1, "t.jsonl"));
  auto l = lines(dir_ / "t.jsonl");
  ASSERT_EQ(l.size(), 4u);
  // Simulate a write cut short: the last record loses its second half.
  {
    std::ofstream out(dir_ / "t.jsonl", std::ios::trunc | std::ios::binary);
    out << l[0] << "\n" << l[1] << "\n" << l[2] << "\n" << l[3].substr(0, l[3].size() / 2);
  }
  const std::uint64_t cut_run = json::parse(l[3])["run"];
  std::ostringstream progress;
  BatchOptions o = options(3, 1, "t.jsonl");
  o.progress = &progress;
  const BatchOutcome out = run_batch(e, o);
  EXPECT_EQ(out.ran, 1u);
  EXPECT_EQ(out.records.size(), 3u);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_NE(progress.str().find("warning: "), std::string::npos) << progress.str();
  EXPECT_NE(progress.str().find("incomplete"), std::string::npos) << progress.str();
  const auto after = lines(dir_ / "t.jsonl");
  ASSERT_EQ(after.size(), 4u);
  for (const auto& line : after) EXPECT_TRUE(json::accept(line)) << line;
  EXPECT_EQ(json::parse(after[3])["run"], cut_run);
  EXPECT_TRUE(read_results_file(dir_ / "t.jsonl").warnings.empty());
}

TEST_F(Batch, RefusesTheFileOfAnotherBatch) {
  run_batch(tiny(), options(2, 1, "x.jsonl"));
  const auto refused = [&](const Experiment& e, std::uint64_t seed) {
    try {
      run_batch(e, options(2, 1, "x.jsonl", seed));
    } catch (const BatchError& err) {
      return std::string(err.what());
    }
    return std::string("(accepted)");
  };
  const std::string duration = refused(tiny(3), 11);
  EXPECT_NE(duration.find("was made by a different batch: config.duration_s is 2.0 in the file, 3.0 here"),
            std::string::npos)
      << duration;
  const std::string seed = refused(tiny(), 12);
  EXPECT_NE(seed.find("batch_seed is 11 in the file, 12 here"), std::string::npos) << seed;
  Experiment more = tiny();
  more.world.robots = 6;
  EXPECT_NE(refused(more, 11).find("config.swarm.robots"), std::string::npos);
  // The file's own seed and threads are not part of the batch.
  Experiment threads = tiny();
  threads.world.threads = 4;
  threads.world.seed = 77;
  EXPECT_EQ(refused(threads, 11), "(accepted)");
  EXPECT_EQ(lines(dir_ / "x.jsonl").size(), 3u);

  // Records without a header cannot be checked.
  {
    std::ofstream out(dir_ / "nohead.jsonl");
    RunRecord r;
    out << record_json(r).dump() << "\n";
  }
  EXPECT_THROW(run_batch(tiny(), options(2, 1, "nohead.jsonl")), BatchError);
}

TEST_F(Batch, CsvResultsWithSidecar) {
  const Experiment e = tiny();
  const BatchOutcome a = run_batch(e, options(3, 2, "r.csv"));
  const auto l = lines(dir_ / "r.csv");
  ASSERT_EQ(l.size(), 4u);
  EXPECT_EQ(l[0], csv_header_line());
  EXPECT_TRUE(fs::exists(dir_ / "r.csv.header.json"));
  const BatchOutcome b = run_batch(e, options(4, 2, "r.csv"));
  EXPECT_EQ(b.ran, 1u);
  EXPECT_EQ(b.reused, 3u);
  // Records read back from the CSV equal those the runs produced.
  EXPECT_EQ(std::vector<RunRecord>(b.records.begin(), b.records.begin() + 3), a.records);
  Experiment other = tiny(3);
  EXPECT_THROW(run_batch(other, options(4, 1, "r.csv")), BatchError);
}

TEST_F(Batch, CancelLeavesAValidResumableFile) {
  const Experiment e = tiny(20);  // 200 steps: long enough to be cancelled mid-run
  std::atomic<bool> cancel{false};
  BatchOptions o = options(6, 2, "c.jsonl");
  o.cancel = &cancel;
  o.on_record = [&](const RunRecord&) { cancel = true; };
  const BatchOutcome out = run_batch(e, o);
  EXPECT_TRUE(out.interrupted);
  EXPECT_GE(out.ran, 1u);
  EXPECT_LT(out.ran, 6u);
  const auto contents = read_results_file(dir_ / "c.jsonl");
  EXPECT_TRUE(contents.warnings.empty());
  EXPECT_EQ(contents.records.size(), out.ran);

  const BatchOutcome rest = run_batch(e, options(6, 2, "c.jsonl"));
  EXPECT_FALSE(rest.interrupted);
  EXPECT_EQ(rest.reused, out.ran);
  EXPECT_EQ(rest.ran, 6u - out.ran);
  EXPECT_EQ(rest.records.size(), 6u);
}

TEST_F(Batch, BadExperimentFailsBeforeAnyRun) {
  Experiment e = tiny();
  e.world.robots = 0;
  EXPECT_THROW(run_batch(e, options(2, 1, "bad.jsonl")), ExperimentError);
  EXPECT_FALSE(fs::exists(dir_ / "bad.jsonl"));
  EXPECT_THROW(run_batch(tiny(), options(0, 1, "zero.jsonl")), BatchError);
}

TEST_F(Batch, ProgressLinesWhenNotATerminal) {
  std::ostringstream progress;
  BatchOptions o = options(3, 1, "p.jsonl");
  o.progress = &progress;
  o.label = "[p] ";
  run_batch(tiny(), o);
  const std::string s = progress.str();
  EXPECT_NE(s.find("[p] tiny: 3 of 3 runs to do"), std::string::npos) << s;
  EXPECT_NE(s.find("[p] runs 3/3  successes 0"), std::string::npos) << s;
  EXPECT_EQ(s.find('\r'), std::string::npos) << s;
}

}  // namespace
}  // namespace tsswarm::app
