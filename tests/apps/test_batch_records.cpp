// Batch result records: from a run's results JSON, to and from JSON lines and
// CSV, and reading a results file back (header, truncated or damaged lines).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tsswarm/app/batch.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/hal/random_stream.hpp"

namespace tsswarm::app {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json ts_results() {
  return json::parse(R"({
    "seed": 1234, "robots": 20, "arena": {"sides": 6, "side_m": 0.9},
    "simulated_time_s": 1450.3, "wall_time_s": 2.5, "state_hash": "0x00000000000000ab",
    "task_sequencing": {
      "variant": "mark1", "m": 3, "hidden_sequence": ["green", "red", "blue"],
      "sequences": 10, "sequence_times_s": [455.1, 500.0],
      "time_to_1_s": 455.1, "time_to_5_s": 900.0, "time_to_10_s": 1450.3,
      "chain_complete_s": 300.2, "chain_members": 9, "success": true, "failure_cause": null
    }})");
}

TEST(BatchRecord, FromTaskSequencingResults) {
  const RunRecord r = record_from_results(7, ts_results());
  EXPECT_EQ(r.run, 7u);
  EXPECT_EQ(r.seed, 1234u);
  EXPECT_EQ(r.robots, 20);
  EXPECT_DOUBLE_EQ(r.arena_side_m, 0.9);
  EXPECT_EQ(r.variant, "mark1");
  EXPECT_EQ(r.m, 3);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.sequences, 10);
  EXPECT_EQ(r.time_to_1_s, 455.1);
  EXPECT_EQ(r.time_to_5_s, 900.0);
  EXPECT_EQ(r.time_to_10_s, 1450.3);
  EXPECT_EQ(r.chain_complete_s, 300.2);
  EXPECT_EQ(r.chain_members, 9);
  EXPECT_FALSE(r.failure_cause.has_value());
  EXPECT_DOUBLE_EQ(r.simulated_time_s, 1450.3);
  EXPECT_DOUBLE_EQ(r.wall_time_s, 2.5);
  EXPECT_EQ(r.state_hash, "0x00000000000000ab");
}

TEST(BatchRecord, UnreachedMarksAndCauseOfAFailedRun) {
  json j = ts_results();
  auto& ts = j["task_sequencing"];
  ts["sequences"] = 3;
  ts["time_to_5_s"] = nullptr;
  ts["time_to_10_s"] = nullptr;
  ts["chain_complete_s"] = nullptr;
  ts["success"] = false;
  ts["failure_cause"] = "no chain";
  const RunRecord r = record_from_results(0, j);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.sequences, 3);
  EXPECT_EQ(r.time_to_1_s, 455.1);
  EXPECT_FALSE(r.time_to_5_s.has_value());
  EXPECT_FALSE(r.time_to_10_s.has_value());
  EXPECT_FALSE(r.chain_complete_s.has_value());
  EXPECT_EQ(r.failure_cause, "no chain");
}

TEST(BatchRecord, NoTaskSequencingBlockIsNotATaskSequencingRun) {
  json j = ts_results();
  j.erase("task_sequencing");
  const RunRecord r = record_from_results(2, j);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.m.has_value());
  EXPECT_FALSE(r.sequences.has_value());
  EXPECT_FALSE(r.time_to_1_s.has_value());
  EXPECT_FALSE(r.chain_members.has_value());
  EXPECT_EQ(r.failure_cause, std::string(kNoTaskSequencing));
  EXPECT_EQ(r.robots, 20);
}

TEST(BatchRecord, MistypedFieldsAreNullNotACrash) {
  json j = ts_results();
  auto& ts = j["task_sequencing"];
  ts["m"] = "three";
  ts["time_to_1_s"] = "soon";
  ts["success"] = 1;  // not a boolean
  ts["chain_members"] = 9.5;
  ts.erase("sequences");
  const RunRecord r = record_from_results(0, j);
  EXPECT_FALSE(r.m.has_value());
  EXPECT_FALSE(r.time_to_1_s.has_value());
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.chain_members.has_value());
  EXPECT_FALSE(r.sequences.has_value());
  EXPECT_EQ(r.time_to_5_s, 900.0);

  // Not even an object.
  j["task_sequencing"] = json::array();
  EXPECT_EQ(record_from_results(0, j).failure_cause, std::string(kNoTaskSequencing));
}

TEST(BatchRecord, JsonRoundTrip) {
  RunRecord r = record_from_results(5, ts_results());
  r.point = "s1-n28";
  r.setting = 1;
  const json line = json::parse(record_json(r).dump());
  EXPECT_EQ(line["kind"], "run");
  EXPECT_EQ(line["run"], 5);
  EXPECT_TRUE(line["failure_cause"].is_null());
  EXPECT_EQ(record_from_json(line), r);

  RunRecord none = record_from_results(3, json::parse(R"({"seed": 9, "robots": 4})"));
  EXPECT_EQ(record_from_json(json::parse(record_json(none).dump())), none);
}

TEST(BatchRecord, JsonWithoutRunOrSeedIsRejected) {
  EXPECT_THROW(record_from_json(json::parse(R"({"kind": "run", "seed": 1})")), BatchError);
  EXPECT_THROW(record_from_json(json::parse(R"({"kind": "run", "run": -1, "seed": 1})")), BatchError);
  EXPECT_THROW(record_from_json(json::parse(R"([1, 2])")), BatchError);
}

TEST(BatchRecord, CsvRoundTripKeepsEveryValue) {
  RunRecord r = record_from_results(11, ts_results());
  r.failure_cause = "chain overstepped a guardian, \"twice\"";
  r.point = "p,1";
  r.setting = 4;
  r.seed = 18446744073709551615ULL;
  r.time_to_1_s = 0.1 + 0.2;  // not a short decimal: must still round-trip exactly
  const std::string line = csv_line(r);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(record_from_csv(line), r);

  RunRecord none;
  none.run = 0;
  none.failure_cause = std::string(kNoTaskSequencing);
  EXPECT_EQ(record_from_csv(csv_line(none)), none);
  // An empty string stays distinct from null.
  none.variant = "";
  EXPECT_EQ(record_from_csv(csv_line(none)), none);
}

TEST(BatchRecord, CsvColumnsStartWithTheBriefOrder) {
  const std::string head = csv_header_line();
  EXPECT_EQ(head.rfind("run,seed,robots,arena_side_m,m,success,sequences,time_to_1_s,time_to_5_s,time_to_10_s,"
                       "chain_complete_s,chain_members,failure_cause,simulated_time_s,wall_time_s",
                       0),
            0u)
      << head;
  EXPECT_THROW(record_from_csv("1,2,3"), BatchError);
  std::string bad = csv_line(RunRecord{});
  bad.replace(bad.find("false"), 5, "maybe");
  EXPECT_THROW(record_from_csv(bad), BatchError);
}

TEST(BatchSeeds, DerivedFromTheBatchSeed) {
  EXPECT_EQ(run_seed(42, 0), hal::derive_seed(42, 0));
  EXPECT_EQ(run_seed(42, 9), hal::derive_seed(42, 9));
  EXPECT_NE(run_seed(42, 0), run_seed(42, 1));
  const Experiment base = parse_experiment_text("duration_s = 1\n[swarm]\nthreads = 4\nseed = 3\n", "x.toml");
  const Experiment e = run_experiment_for(base, 42, 3);
  EXPECT_EQ(e.world.seed, hal::derive_seed(42, 3));
  EXPECT_EQ(e.world.threads, 1);
  EXPECT_TRUE(e.output.quiet);
}

TEST(BatchHeader, IdentityIgnoresSeedAndThreadsButNotTheRest) {
  Experiment a = parse_experiment_text("duration_s = 5\n[swarm]\nrobots = 4\n", "a.toml");
  Experiment b = a;
  b.world.seed = 99;
  b.world.threads = 8;
  EXPECT_EQ(header_mismatch(batch_header(a, 1), batch_header(b, 1)), "");
  EXPECT_EQ(batch_header(a, 1)["config_hash"], batch_header(b, 1)["config_hash"]);

  const std::string seed = header_mismatch(batch_header(a, 1), batch_header(a, 2));
  EXPECT_NE(seed.find("batch_seed is 1 in the file, 2 here"), std::string::npos) << seed;

  b = a;
  b.world.robots = 6;
  const std::string robots = header_mismatch(batch_header(a, 1), batch_header(b, 1));
  EXPECT_NE(robots.find("config.swarm.robots is 4 in the file, 6 here"), std::string::npos) << robots;
  EXPECT_NE(batch_header(a, 1)["config_hash"], batch_header(b, 1)["config_hash"]);

  const std::string point = header_mismatch(batch_header(a, 1, "p0", 0), batch_header(a, 1, "p0", 1));
  EXPECT_NE(point.find("setting"), std::string::npos) << point;

  // A key the file's header does not have (an older tsswarm) is a difference too.
  json old = batch_header(a, 1);
  old["config"]["rab"].erase("occlusion");
  const std::string missing = header_mismatch(old, batch_header(a, 1));
  EXPECT_NE(missing.find("config.rab.occlusion is absent in the file"), std::string::npos) << missing;
  EXPECT_NE(header_mismatch(json::parse(R"({"kind": "header"})"), batch_header(a, 1)), "");
}

class ResultsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tsswarm-records-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& p, const std::string& text) const { std::ofstream(p, std::ios::binary) << text; }
  std::string header_line() const {
    return batch_header(parse_experiment_text("duration_s = 1\n", "a.toml"), 1).dump() + "\n";
  }
  static std::string run_line(std::uint64_t i) {
    RunRecord r;
    r.run = i;
    r.seed = run_seed(1, i);
    r.failure_cause = std::string(kNoTaskSequencing);
    return record_json(r).dump() + "\n";
  }
  fs::path dir_;
};

TEST_F(ResultsFile, MissingOrEmptyFileIsEmpty) {
  const auto c = read_results_file(dir_ / "none.jsonl");
  EXPECT_FALSE(c.header.has_value());
  EXPECT_TRUE(c.records.empty());
  write(dir_ / "empty.jsonl", "");
  EXPECT_TRUE(read_results_file(dir_ / "empty.jsonl").records.empty());
}

TEST_F(ResultsFile, ReadsHeaderAndRecords) {
  const std::string text = header_line() + run_line(0) + run_line(2);
  write(dir_ / "r.jsonl", text);
  const auto c = read_results_file(dir_ / "r.jsonl");
  ASSERT_TRUE(c.header.has_value());
  EXPECT_EQ((*c.header)["kind"], "header");
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[1].run, 2u);
  EXPECT_EQ(c.valid_bytes, text.size());
  EXPECT_TRUE(c.warnings.empty());
}

TEST_F(ResultsFile, IncompleteLastLineIsDroppedWithAWarning) {
  const std::string good = header_line() + run_line(0) + run_line(1);
  const std::string partial = run_line(2).substr(0, 30);
  write(dir_ / "r.jsonl", good + partial);
  const auto c = read_results_file(dir_ / "r.jsonl");
  EXPECT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.valid_bytes, good.size());
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("line 4 is incomplete"), std::string::npos) << c.warnings[0];

  // Even a complete-looking record without its newline is dropped: the write
  // was cut before it ended.
  write(dir_ / "r2.jsonl", good + run_line(2).substr(0, run_line(2).size() - 1));
  const auto c2 = read_results_file(dir_ / "r2.jsonl");
  EXPECT_EQ(c2.records.size(), 2u);
  EXPECT_EQ(c2.warnings.size(), 1u);
}

TEST_F(ResultsFile, DamagedLineBeforeTheLastIsAnError) {
  write(dir_ / "r.jsonl", header_line() + "{not json\n" + run_line(1));
  try {
    read_results_file(dir_ / "r.jsonl");
    FAIL() << "expected a BatchError";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl:2: not a JSON record"), std::string::npos) << e.what();
  }
  // The same damage on the last line is an interrupted write.
  write(dir_ / "r2.jsonl", header_line() + run_line(0) + "{not json\n");
  const auto c = read_results_file(dir_ / "r2.jsonl");
  EXPECT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.warnings.size(), 1u);
}

TEST_F(ResultsFile, DuplicateRunKeepsTheFirst) {
  write(dir_ / "r.jsonl", header_line() + run_line(0) + run_line(0));
  const auto c = read_results_file(dir_ / "r.jsonl");
  EXPECT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.warnings.size(), 1u);
}

TEST_F(ResultsFile, ForeignLinesAreRejected) {
  write(dir_ / "r.jsonl", "{\"hello\": 1}\n" + run_line(0));
  EXPECT_THROW(read_results_file(dir_ / "r.jsonl"), BatchError);
  write(dir_ / "r.csv", "a,b,c\n" + csv_line(RunRecord{}) + "\n");
  EXPECT_THROW(read_results_file(dir_ / "r.csv"), BatchError);
}

TEST_F(ResultsFile, CsvWithSidecarHeader) {
  RunRecord r;
  r.run = 3;
  write(dir_ / "r.csv", csv_header_line() + "\n" + csv_line(r) + "\n" + "3,4");
  write(csv_header_sidecar(dir_ / "r.csv"), header_line());
  EXPECT_EQ(csv_header_sidecar(dir_ / "r.csv"), dir_ / "r.csv.header.json");
  const auto c = read_results_file(dir_ / "r.csv");
  ASSERT_TRUE(c.header.has_value());
  EXPECT_TRUE(c.had_csv_columns);
  ASSERT_EQ(c.records.size(), 1u);
  EXPECT_EQ(c.records[0], r);
  EXPECT_EQ(c.warnings.size(), 1u);  // the "3,4" tail
}

TEST(BatchProgressLine, CountsAndEta) {
  EXPECT_EQ(batch_progress_line(3, 10, 2, 3, 30.0), "runs 3/10  successes 2  elapsed 0:00:30  ETA 0:01:10");
  // 2 of the done runs were read from the file: the pace is 1 run / 10 s.
  EXPECT_EQ(batch_progress_line(3, 10, 0, 1, 10.0), "runs 3/10  successes 0  elapsed 0:00:10  ETA 0:01:10");
  EXPECT_EQ(batch_progress_line(0, 10, 0, 0, 1.0), "runs 0/10  successes 0  elapsed 0:00:01  ETA ?");
  EXPECT_EQ(batch_progress_line(10, 10, 7, 10, 3661.0), "runs 10/10  successes 7  elapsed 1:01:01  ETA 0:00:00");
}

}  // namespace
}  // namespace tsswarm::app
