// The batch summary on hand-made records: S_TC, quantiles over the runs that
// reached a mark, the RTD median over all runs, chain members.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <sstream>

#include "tsswarm/app/batch_summary.hpp"

namespace tsswarm::app {
namespace {

RunRecord rec(std::uint64_t run, bool success, std::optional<double> t1, std::optional<double> t5,
              std::optional<double> t10, std::optional<int> members) {
  RunRecord r;
  r.run = run;
  r.success = success;
  r.time_to_1_s = t1;
  r.time_to_5_s = t5;
  r.time_to_10_s = t10;
  r.chain_members = members;
  if (!success) r.failure_cause = "no chain";
  return r;
}

TEST(Quantile, LinearInterpolationLikeNumpy) {
  const std::vector<double> v = {10, 20, 30, 40};
  EXPECT_DOUBLE_EQ(quantile_linear(v, 0.0), 10);
  EXPECT_DOUBLE_EQ(quantile_linear(v, 0.25), 17.5);  // h = 0.75
  EXPECT_DOUBLE_EQ(quantile_linear(v, 0.5), 25);
  EXPECT_DOUBLE_EQ(quantile_linear(v, 0.75), 32.5);
  EXPECT_DOUBLE_EQ(quantile_linear(v, 1.0), 40);
  const std::vector<double> one = {7};
  EXPECT_DOUBLE_EQ(quantile_linear(one, 0.5), 7);
  EXPECT_THROW(quantile_linear(std::vector<double>{}, 0.5), std::invalid_argument);

  const auto q = quantiles({5, 1, 4, 2, 3});
  ASSERT_TRUE(q.has_value());
  EXPECT_DOUBLE_EQ(q->min, 1);
  EXPECT_DOUBLE_EQ(q->q25, 2);
  EXPECT_DOUBLE_EQ(q->median, 3);
  EXPECT_DOUBLE_EQ(q->q75, 4);
  EXPECT_DOUBLE_EQ(q->max, 5);
  EXPECT_FALSE(quantiles({}).has_value());
}

TEST(RtdMedian, UnreachedRunsCountAsInfinity) {
  // k = 5: the 3rd smallest of {100, 200, 300, inf, inf}.
  EXPECT_EQ(rtd_median({300, 100, 200}, 5), 300.0);
  // k = 5, only 2 reached: fewer than half.
  EXPECT_FALSE(rtd_median({100, 200}, 5).has_value());
  // k = 4, exactly half reached: the RTD reaches 1/2 at the 2nd time.
  EXPECT_EQ(rtd_median({250, 100}, 4), 250.0);
  EXPECT_FALSE(rtd_median({100}, 4).has_value());
  // k = 4, all reached: the lower median, not the mean of the middle two.
  EXPECT_EQ(rtd_median({10, 20, 30, 40}, 4), 20.0);
  EXPECT_EQ(rtd_median({42}, 1), 42.0);
  EXPECT_FALSE(rtd_median({}, 1).has_value());
  EXPECT_FALSE(rtd_median({}, 0).has_value());
}

TEST(BatchSummary, HandComputed) {
  // 6 runs; 4 successes.
  const std::vector<RunRecord> rs = {
      rec(0, true, 400, 800, 1400, 9),     rec(1, true, 500, 900, 1500, 10),
      rec(2, false, 600, std::nullopt, std::nullopt, 8), rec(3, true, 300, 700, 1300, 9),
      rec(4, false, std::nullopt, std::nullopt, std::nullopt, std::nullopt), rec(5, true, 450, 1000, 2000, 11),
  };
  const BatchSummary s = summarize(rs);
  EXPECT_EQ(s.runs, 6u);
  EXPECT_EQ(s.successes, 4u);
  EXPECT_DOUBLE_EQ(s.success_ratio, 4.0 / 6.0);

  // 1 sequence: 5 reached: 300 400 450 500 600.
  EXPECT_EQ(s.marks[0].sequences, 1);
  EXPECT_EQ(s.marks[0].reached, 5u);
  ASSERT_TRUE(s.marks[0].of_reached.has_value());
  EXPECT_DOUBLE_EQ(s.marks[0].of_reached->min, 300);
  EXPECT_DOUBLE_EQ(s.marks[0].of_reached->q25, 400);
  EXPECT_DOUBLE_EQ(s.marks[0].of_reached->median, 450);
  EXPECT_DOUBLE_EQ(s.marks[0].of_reached->q75, 500);
  EXPECT_DOUBLE_EQ(s.marks[0].of_reached->max, 600);
  // Over all 6 runs (inf for run 4): 3rd smallest = 450.
  EXPECT_EQ(s.marks[0].rtd_median, 450.0);

  // 10 sequences: 4 reached: 1300 1400 1500 2000 -> median over reached 1450,
  // over all six runs the 3rd smallest = 1500.
  EXPECT_EQ(s.marks[2].reached, 4u);
  EXPECT_DOUBLE_EQ(s.marks[2].of_reached->median, 1450);
  EXPECT_DOUBLE_EQ(s.marks[2].of_reached->q25, 1375);
  EXPECT_EQ(s.marks[2].rtd_median, 1500.0);

  // Chain members over the 5 runs reporting it: 8 9 9 10 11.
  EXPECT_EQ(s.with_chain_members, 5u);
  EXPECT_EQ(s.median_chain_members, 9.0);

  const auto j = summary_json(s);
  EXPECT_EQ(j["runs"], 6);
  EXPECT_EQ(j["successes"], 4);
  EXPECT_DOUBLE_EQ(j["success_ratio"].get<double>(), 4.0 / 6.0);
  EXPECT_EQ(j["median_time_to_1_s"], 450.0);
  EXPECT_EQ(j["median_time_to_5_s"], 900.0);  // 700 800 900 1000 inf inf -> 3rd
  EXPECT_EQ(j["median_time_to_10_s"], 1500.0);
  EXPECT_EQ(j["median_chain_members"], 9.0);
  EXPECT_EQ(j["runs_reaching"]["5"], 4);
  EXPECT_EQ(j["time_quantiles_of_reached_s"]["1"]["q75"], 500.0);
}

TEST(BatchSummary, FewerThanHalfReachedIsNull) {
  const std::vector<RunRecord> rs = {rec(0, false, 100, std::nullopt, std::nullopt, 5),
                                     rec(1, false, std::nullopt, std::nullopt, std::nullopt, std::nullopt),
                                     rec(2, false, std::nullopt, std::nullopt, std::nullopt, std::nullopt)};
  const auto j = summary_json(summarize(rs));
  EXPECT_TRUE(j["median_time_to_1_s"].is_null());
  EXPECT_TRUE(j["median_time_to_10_s"].is_null());
  EXPECT_EQ(j["time_quantiles_of_reached_s"]["1"]["median"], 100.0);
  EXPECT_TRUE(j["time_quantiles_of_reached_s"]["10"].is_null());
  EXPECT_EQ(j["success_ratio"], 0.0);
  EXPECT_EQ(j["median_chain_members"], 5.0);
}

TEST(BatchSummary, RandomWalkRecordsGiveNoTimes) {
  std::vector<RunRecord> rs(4);
  for (std::uint64_t i = 0; i < rs.size(); ++i) {
    rs[i].run = i;
    rs[i].failure_cause = std::string(kNoTaskSequencing);
  }
  const auto j = summary_json(summarize(rs));
  EXPECT_EQ(j["runs"], 4);
  EXPECT_EQ(j["successes"], 0);
  EXPECT_TRUE(j["median_time_to_1_s"].is_null());
  EXPECT_TRUE(j["median_chain_members"].is_null());
  EXPECT_TRUE(summary_json(summarize({}))["median_time_to_1_s"].is_null());
}

TEST(BatchSummary, DoesNotDependOnOrder) {
  std::vector<RunRecord> rs;
  for (std::uint64_t i = 0; i < 11; ++i)
    rs.push_back(rec(i, i % 3 != 0, 100.0 + 37.0 * static_cast<double>((i * 7) % 11),
                     i % 2 ? std::optional<double>(900.0 + static_cast<double>(i)) : std::nullopt, std::nullopt,
                     static_cast<int>(5 + i % 4)));
  const auto ref = summary_json(summarize(rs)).dump();
  std::mt19937 g(5);
  for (int k = 0; k < 5; ++k) {
    std::shuffle(rs.begin(), rs.end(), g);
    EXPECT_EQ(summary_json(summarize(rs)).dump(), ref);
  }
}

TEST(BatchSummary, PrintsTheRatioAndMarks) {
  const std::vector<RunRecord> rs = {rec(0, true, 400, 800, 1400, 9), rec(1, false, std::nullopt, std::nullopt,
                                                                          std::nullopt, std::nullopt)};
  std::ostringstream out;
  print_batch_summary(out, summarize(rs), "mark1-3 batch (seed 1)");
  const std::string s = out.str();
  EXPECT_NE(s.find("mark1-3 batch (seed 1): 2 runs, 1 successes, S_TC = 0.500"), std::string::npos) << s;
  EXPECT_NE(s.find("   1/2"), std::string::npos) << s;
  EXPECT_NE(s.find("400.0 s"), std::string::npos) << s;  // RTD 50 % mark for 1 sequence: 1st of 2
  EXPECT_NE(s.find("chain members: median 9.0"), std::string::npos) << s;
}

}  // namespace
}  // namespace tsswarm::app
