// tsswarm batch, grid and run --movie through the executable: exit codes,
// messages, the --json summary line, resuming, Ctrl-C.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
  int code;
  std::string out, err;
};

class BatchCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tsswarm-batchcli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("tiny.toml", "name = \"tiny\"\nduration_s = 1\n[swarm]\nrobots = 4\nseed = 9\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }
  // Runs a bash script in the temp dir; `tsswarm` stands for the tool.
  Result sh(const std::string& script) const {
    // "$TSSWARM" rather than a function for a command put in the background,
    // so that $! is the tool's own pid.
    std::ofstream(dir_ / "script.sh") << "TSSWARM='" << TSSWARM_EXE << "'\ntsswarm() { \"$TSSWARM\" \"$@\"; }\n"
                                      << script << "\n";
    const std::string cmd = "cd '" + dir_.string() + "' && bash script.sh >'" + (dir_ / "stdout").string() +
                            "' 2>'" + (dir_ / "stderr").string() + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout"), slurp(dir_ / "stderr")};
  }
  Result run(const std::string& args) const { return sh("tsswarm " + args); }

  fs::path dir_;
};

void expect_usage_error(const Result& r, const std::string& words) {
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("tsswarm: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
}

TEST_F(BatchCli, BadBatchArguments) {
  expect_usage_error(run("batch tiny.toml --runs 0"), "--runs must be at least 1, got 0");
  expect_usage_error(run("batch tiny.toml --runs -3"), "--runs must be at least 1");
  expect_usage_error(run("batch tiny.toml"), "--runs");
  expect_usage_error(run("batch missing.toml --runs 2"), "missing.toml");
  expect_usage_error(run("batch tiny.toml --runs 2 --jobs -1"), "--jobs");
  expect_usage_error(run("batch tiny.toml --runs 2 --robots 0"), "swarm.robots");
}

TEST_F(BatchCli, BadGridAndMovieArguments) {
  expect_usage_error(run("grid nogrid.toml"), "nogrid.toml");
  expect_usage_error(run("run tiny.toml --movie m.mp4"), ".avi");
  expect_usage_error(run("run tiny.toml --movie m.avi --movie-every 0"), "--movie-every");
}

TEST_F(BatchCli, SummaryAndJsonLastLine) {
  const Result r = run("batch tiny.toml --runs 3 --seed 4 --jobs 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto out = lines(r.out);
  ASSERT_FALSE(out.empty());
  const json j = json::parse(out.back());
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["successes"], 0);
  EXPECT_EQ(j["success_ratio"], 0.0);
  for (const char* k : {"median_time_to_1_s", "median_time_to_5_s", "median_time_to_10_s", "median_chain_members"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_TRUE(j[k].is_null()) << k;  // random walk: no task-sequencing block
  }
  EXPECT_EQ(j["batch_seed"], 4);
  EXPECT_NE(r.out.find("tiny batch (seed 4): 3 runs, 0 successes, S_TC = 0.000"), std::string::npos) << r.out;
  // Default results file; header + 3 records.
  const auto file = lines(slurp(dir_ / "out" / "tiny-batch-4.jsonl"));
  ASSERT_EQ(file.size(), 4u);
  EXPECT_EQ(json::parse(file[0])["kind"], "header");
  // Progress on stderr, plain lines (not a terminal).
  EXPECT_NE(r.err.find("runs 3/3"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\r'), std::string::npos);

  // Again: nothing to run.
  const Result again = run("batch tiny.toml --runs 3 --seed 4 --json");
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("(0 new, 3 already there)"), std::string::npos) << again.out;
  EXPECT_EQ(json::parse(lines(again.out).back()), j);
  // Another experiment into the same file is refused, naming the key.
  const Result other = run("batch tiny.toml --runs 3 --seed 4 --duration 2");
  expect_usage_error(other, "config.duration_s is 1");
  const Result seed = run("batch tiny.toml --runs 3 --seed 5 --results out/tiny-batch-4.jsonl");
  expect_usage_error(seed, "batch_seed is 4 in the file, 5 here");
}

TEST_F(BatchCli, CsvAndJobsGiveTheSameRecords) {
  ASSERT_EQ(run("batch tiny.toml --runs 4 --jobs 1 --results a.csv -q").code, 0);
  ASSERT_EQ(run("batch tiny.toml --runs 4 --jobs 2 --results b.csv -q").code, 0);
  // Same rows once sorted by run and with the wall time column blanked.
  const auto normalise = [&](const std::string& name) {
    auto l = lines(slurp(dir_ / name));
    for (auto& row : l) {
      // wall_time_s is column 15 (index 14).
      std::vector<std::string> f;
      std::stringstream ss(row);
      for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
      if (f.size() > 14 && f[0] != "run") f[14] = "";
      row.clear();
      for (std::size_t i = 0; i < f.size(); ++i) row += (i ? "," : "") + f[i];
    }
    std::sort(l.begin() + 1, l.end());
    return l;
  };
  const auto a = normalise("a.csv"), b = normalise("b.csv");
  EXPECT_EQ(a.size(), 5u);
  EXPECT_EQ(a, b);
  EXPECT_TRUE(fs::exists(dir_ / "a.csv.header.json"));
}

TEST_F(BatchCli, CtrlCLeavesAResumableFile) {
  // 40 runs of ~0.15 s each; the signal comes once the first record is in
  // the file (so the handler is installed: a background job starts with
  // SIGINT ignored until then).
  write("long.toml", "name = \"long\"\nduration_s = 300\n[swarm]\nrobots = 20\n");
  const Result r = sh(
      "\"$TSSWARM\" batch long.toml --runs 40 --jobs 2 --results l.jsonl & pid=$!\n"
      "for i in $(seq 400); do [ -f l.jsonl ] && [ \"$(wc -l < l.jsonl)\" -ge 2 ] && break; sleep 0.02; done\n"
      "kill -INT $pid; wait $pid; echo \"exit=$?\"");
  EXPECT_NE(r.out.find("exit=130"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run the same command again"), std::string::npos) << r.err;
  const std::string text = slurp(dir_ / "l.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const auto l = lines(text);
  for (const auto& line : l) EXPECT_TRUE(json::accept(line)) << line;
  ASSERT_LT(l.size(), 41u);
  // Resume up to the highest recorded index: only the runs missing below it
  // (abandoned in flight) are run.
  const std::size_t recorded = l.size() - 1;
  std::size_t k = 1;
  for (std::size_t i = 1; i < l.size(); ++i) k = std::max<std::size_t>(k, json::parse(l[i])["run"].get<std::size_t>() + 1);
  const Result again = run("batch long.toml --runs " + std::to_string(k) + " --results l.jsonl");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.out.find("(" + std::to_string(k - recorded) + " new, " + std::to_string(recorded) + " already there)"),
            std::string::npos)
      << again.out;
  EXPECT_EQ(lines(slurp(dir_ / "l.jsonl")).size(), k + 1);
}

TEST_F(BatchCli, Grid) {
  write("g.toml",
        "base = \"tiny.toml\"\nruns = 2\n"
        "[[point]]\nname = \"a\"\nsetting = 0\nset = [\"swarm.robots=3\"]\n"
        "[[point]]\nname = \"b\"\nsetting = 1\nset = [\"swarm.robots=5\", \"arena.side_m=1.27\"]\n");
  const Result r = run("grid g.toml --out res --json --seed 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "res" / "a.jsonl"));
  EXPECT_TRUE(fs::exists(dir_ / "res" / "b.jsonl"));
  EXPECT_NE(r.out.find("a: setting 0, 3 robots"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("med_t10"), std::string::npos) << r.out;  // the table
  const json j = json::parse(lines(r.out).back());
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_EQ(j["points"][1]["point"], "b");
  EXPECT_EQ(j["points"][1]["robots"], 5);
  EXPECT_EQ(j["points"][1]["arena_side_m"], 1.27);
  EXPECT_EQ(j["points"][1]["runs"], 2);
  EXPECT_EQ(j["points"][1]["setting"], 1);

  expect_usage_error(run("grid g.toml --out res --only c"), "no such point");
  const Result only = run("grid g.toml --out res2 --only b --runs 1");
  ASSERT_EQ(only.code, 0) << only.err;
  EXPECT_FALSE(fs::exists(dir_ / "res2" / "a.jsonl"));
  EXPECT_EQ(lines(slurp(dir_ / "res2" / "b.jsonl")).size(), 2u);
}

TEST_F(BatchCli, RunWritesAMovie) {
  const Result r = run("run tiny.toml --out o --movie o/m.avi --movie-every 5 --movie-size 160");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(2 frames)"), std::string::npos) << r.out;  // 10 steps / 5
  cv::VideoCapture cap((dir_ / "o" / "m.avi").string());
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  for (cv::Mat f; cap.read(f);) ++n;
  EXPECT_EQ(n, 2);
  EXPECT_TRUE(fs::exists(dir_ / "o" / "tiny-seed9.json"));  // the usual outputs too

  const Result frames = run("run tiny.toml --out o --frames o/frames --movie-every 2");
  ASSERT_EQ(frames.code, 0) << frames.err;
  int pngs = 0;
  for (const auto& f : fs::directory_iterator(dir_ / "o" / "frames")) pngs += f.path().extension() == ".png";
  EXPECT_EQ(pngs, 5);
}

}  // namespace
