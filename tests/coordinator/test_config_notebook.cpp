// The configuration file (errors name the file, line and key) and the
// notebook file (JSON lines; a cut last line is dropped with a warning).
#include <gtest/gtest.h>

#include <fstream>

#include "support/fake_rig.hpp"
#include "tsswarm/coordinator/config.hpp"
#include "tsswarm/coordinator/notebook.hpp"

namespace tsswarm::coordinator::test {
namespace {

const char* kGood = R"(name = "lab-mark1-3"
[serial]
port = "/dev/ttyUSB1"
baud = 57600
[experiment]
type = "mark1"
seed = 12
tams = ["TAM1", "TAM2", "TAM3"]
m = 3
task_duration_s = 2
target_sequences = 10
duration_s = 3600
[coordinator]
step_period_s = 0.01
report_period_s = 10.0
[notebook]
path = "out/lab.notebook.jsonl"
results = "out/lab.results.json"
batch_results = "out/lab.runs.jsonl"
)";

std::string error_of(const std::string& text) {
  try {
    (void)parse_config(text, "lab.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(CoordConfig, AGoodFileIsReadWhole) {
  const auto c = parse_config(kGood, "lab.toml");
  EXPECT_EQ(c.name, "lab-mark1-3");
  EXPECT_EQ(c.port, "/dev/ttyUSB1");
  EXPECT_EQ(c.baud, 57600u);
  EXPECT_EQ(c.seed, 12u);
  EXPECT_EQ(c.tams, (std::vector<std::string>{"TAM1", "TAM2", "TAM3"}));
  EXPECT_EQ(c.m, 3);
  EXPECT_DOUBLE_EQ(c.task_duration_s, 2.0);
  EXPECT_DOUBLE_EQ(c.duration_s, 3600.0);
  EXPECT_EQ(c.batch_results, "out/lab.runs.jsonl");
  EXPECT_DOUBLE_EQ(c.vanish_after_s(), 21.0);
  EXPECT_EQ(identity_json(c)["seed"], 12);
}

TEST(CoordConfig, ErrorsNameTheFileTheLineAndTheKey) {
  EXPECT_EQ(error_of(with("baud = 57600", "baud = 1234")),
            "lab.toml:4: serial.baud: unsupported baud rate 1234 (1200 ... 230400, XBee default 9600)");
  EXPECT_EQ(error_of(with("seed = 12", "seed = \"12\"")), "lab.toml:7: experiment.seed: must be an integer");
  EXPECT_EQ(error_of(with("m = 3", "m = 4")), "lab.toml:9: experiment.m: is 4 but experiment.tams lists 3 TAMs");
  EXPECT_EQ(error_of(with("type = \"mark1\"", "type = \"mark3\"")),
            "lab.toml:6: experiment.type: unknown experiment \"mark3\" (known: mark1, mark2)");
  EXPECT_EQ(error_of(with("\"TAM3\"]", "\"TAM1\"]")), "lab.toml:8: experiment.tams: \"TAM1\" is listed twice");
  EXPECT_EQ(error_of(with("\"TAM3\"]", "\"COORD\"]")),
            "lab.toml:8: experiment.tams: \"COORD\" is the coordinator's own node identifier");
  EXPECT_EQ(error_of(with("step_period_s = 0.01", "step_period_s = 0")),
            "lab.toml:14: coordinator.step_period_s: must be > 0 (it is 0.000000)");
  EXPECT_EQ(error_of(with("report_period_s = 10.0", "report_periode_s = 10.0")),
            "lab.toml:15: coordinator.report_periode_s: unknown key");
  EXPECT_NE(error_of(with("tams = [\"TAM1\", \"TAM2\", \"TAM3\"]\nm = 3\n", "")).find("experiment.tams: missing"),
            std::string::npos);
  EXPECT_EQ(error_of("[serial\nport = 1"), error_of("[serial\nport = 1"));
  EXPECT_EQ(error_of("[serial\nport = 1").rfind("lab.toml:1:", 0), 0u) << error_of("[serial\nport = 1");
}

TEST(CoordConfig, TheExampleLabFileIsValid) {
  const auto c = load_config(std::string(TSSWARM_SOURCE_DIR) + "/runtime/coordinator/examples/lab-mark1-3.toml");
  EXPECT_EQ(c.m, 3);
  EXPECT_EQ(c.port, "/dev/ttyUSB0");
  EXPECT_EQ(c.baud, 9600u);
  EXPECT_DOUBLE_EQ(c.step_period_s, 0.01);
}

TEST(CoordConfig, AMissingFileIsNamed) {
  try {
    (void)load_config("/nonexistent/lab.toml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/lab.toml: cannot read the configuration file");
  }
}

TEST(CoordNotebook, LinesAreAppendedAndReadBack) {
  const auto path = test_dir() / "nb.jsonl";
  {
    Notebook nb(path);
    nb.append({{"kind", "header"}});
    nb.append({{"kind", "event"}, {"event", "x"}});
  }
  {
    Notebook nb(path);  // appends
    nb.append({{"kind", "event"}, {"event", "y"}});
  }
  const auto lines = Notebook::read(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[2]["event"], "y");
  EXPECT_TRUE(Notebook::read(test_dir() / "none.jsonl").empty());
}

TEST(CoordNotebook, ACutLastLineIsDroppedWithAWarningAndTruncated) {
  const auto path = test_dir() / "nb.jsonl";
  {
    std::ofstream out(path);
    out << "{\"kind\":\"header\"}\n{\"kind\":\"event\",\"event\":\"a\"}\n{\"kind\":\"ev";
  }
  std::string warning;
  const auto lines = Notebook::read(path, &warning);
  EXPECT_EQ(lines.size(), 2u);
  EXPECT_NE(warning.find(path.string() + ":3: the last line is incomplete"), std::string::npos) << warning;
  Notebook::truncate_damaged_tail(path);
  warning.clear();
  EXPECT_EQ(Notebook::read(path, &warning).size(), 2u);
  EXPECT_TRUE(warning.empty());
  EXPECT_EQ(std::filesystem::file_size(path), std::string("{\"kind\":\"header\"}\n{\"kind\":\"event\",\"event\":\"a\"}\n").size());
}

TEST(CoordNotebook, ADamagedLineInTheMiddleIsAnErrorNamingIt) {
  const auto path = test_dir() / "nb.jsonl";
  {
    std::ofstream out(path);
    out << "{\"kind\":\"header\"}\n{oops\n{\"kind\":\"event\"}\n";
  }
  try {
    (void)Notebook::read(path);
    FAIL();
  } catch (const NotebookError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path.string() + ":2: not a JSON line", 0), 0u) << e.what();
  }
}

TEST(CoordNotebook, EveryEventLineHasItsTimestamps) {
  Rig rig(test_config(test_dir(), 1));
  rig.open();
  ASSERT_TRUE(rig.run_until([&] { return rig.started(); }, 5));
  rig.enter(0);
  rig.run(1.0);
  const auto lines = rig.notebook_lines();
  ASSERT_GT(lines.size(), 5u);
  EXPECT_EQ(lines[0]["kind"], "header");
  EXPECT_EQ(lines[0]["format"], "tsswarm-coordinator-notebook");
  EXPECT_EQ(lines[0]["identity"]["seed"], 7);
  double last_wall = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto& l = lines[i];
    EXPECT_EQ(l["kind"], "event");
    ASSERT_TRUE(l["event"].is_string());
    ASSERT_TRUE(l["wall_s"].is_number()) << l.dump();
    ASSERT_TRUE(l["clock_s"].is_number()) << l.dump();
    EXPECT_GE(l["wall_s"].get<double>(), last_wall);
    last_wall = l["wall_s"].get<double>();
  }
  const auto entered = rig.events("robot_entered");
  ASSERT_EQ(entered.size(), 1u);
  EXPECT_TRUE(entered[0]["step"].is_number_integer());
  EXPECT_NEAR(entered[0]["t_s"].get<double>(), entered[0]["step"].get<double>() * 0.01, 1e-9);
  EXPECT_FALSE(rig.events("set_robot_byte").empty());
  EXPECT_FALSE(rig.events("alive").empty());
  EXPECT_FALSE(rig.events("tam_state").empty());
}

}  // namespace
}  // namespace tsswarm::coordinator::test
