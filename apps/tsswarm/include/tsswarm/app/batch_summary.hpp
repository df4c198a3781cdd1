#pragma once
// The summary of a batch: success ratio S_TC, the distributions of the times
// to 1, 5 and 10 sequences, the median number of chain members. It depends
// only on the set of records, not on their order (docs/batches.md).
#include <array>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tsswarm/app/batch.hpp"

namespace tsswarm::app {

// The sequence counts the thesis reports times for.
inline constexpr std::array<int, 3> kSequenceMarks = {1, 5, 10};

struct Quantiles {
  double min = 0, q25 = 0, median = 0, q75 = 0, max = 0;
};

// Quantile q in [0, 1] of sorted, non-empty `v`, linear interpolation
// between order statistics (numpy's default, Hyndman-Fan type 7).
double quantile_linear(std::span<const double> sorted, double q);
// Min, quartiles and max of `values` (any order); nullopt when empty.
std::optional<Quantiles> quantiles(std::vector<double> values);

// The median of a run-time distribution over all `k` runs, counting a run
// that did not reach the mark as +infinity: the 50 % mark of the empirical
// RTD, i.e. the smallest t with #{runs with time <= t} / k >= 1/2 (the
// ceil(k/2)-th smallest time). nullopt when fewer than half the runs reached
// it. `reached` holds the times of the runs that did (any order).
std::optional<double> rtd_median(std::vector<double> reached, std::uint64_t k);

struct MarkSummary {
  int sequences = 0;                  // 1, 5 or 10
  std::uint64_t reached = 0;          // runs with a time to that many sequences
  std::optional<Quantiles> of_reached;  // over those runs
  std::optional<double> rtd_median;     // over all runs (see rtd_median())
};

struct BatchSummary {
  std::uint64_t runs = 0;
  std::uint64_t successes = 0;
  double success_ratio = 0;  // S_TC = successes / runs (0 for no runs)
  std::array<MarkSummary, 3> marks{};  // for 1, 5, 10 sequences
  std::uint64_t with_chain_members = 0;
  std::optional<double> median_chain_members;  // quantile_linear median over the runs that report it
  std::uint64_t with_chain_complete = 0;
  std::optional<double> median_chain_complete_s;  // likewise, over the runs whose chain closed
};

BatchSummary summarize(std::span<const RunRecord> records);

// The --json object: runs, successes, success_ratio, median_time_to_{1,5,10}_s
// (the rtd_median, null when fewer than half reached), median_chain_members,
// and the quantiles over the runs that reached each mark.
nlohmann::json summary_json(const BatchSummary& s);

// A few lines for the terminal. `title` starts the first line.
void print_batch_summary(std::ostream& out, const BatchSummary& s, const std::string& title);

}  // namespace tsswarm::app
