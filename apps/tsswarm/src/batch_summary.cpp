#include "tsswarm/app/batch_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tsswarm::app {

double quantile_linear(std::span<const double> v, double q) {
  if (v.empty()) throw std::invalid_argument("quantile_linear: no values");
  q = std::clamp(q, 0.0, 1.0);
  const double h = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::optional<Quantiles> quantiles(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  return Quantiles{values.front(), quantile_linear(values, 0.25), quantile_linear(values, 0.5),
                   quantile_linear(values, 0.75), values.back()};
}

std::optional<double> rtd_median(std::vector<double> reached, std::uint64_t k) {
  // The ceil(k/2)-th smallest of the k times, unreached ones being +inf.
  const std::uint64_t rank = (k + 1) / 2;
  if (k == 0 || reached.size() < rank) return std::nullopt;
  std::sort(reached.begin(), reached.end());
  return reached[rank - 1];
}

BatchSummary summarize(std::span<const RunRecord> records) {
  BatchSummary s;
  s.runs = records.size();
  std::vector<double> members, chain;
  std::array<std::vector<double>, 3> times;
  for (const auto& r : records) {
    s.successes += r.success ? 1 : 0;
    for (std::size_t i = 0; i < kSequenceMarks.size(); ++i)
      if (const auto& t = r.time_to(kSequenceMarks[i])) times[i].push_back(*t);
    if (r.chain_members) members.push_back(*r.chain_members);
    if (r.chain_complete_s) chain.push_back(*r.chain_complete_s);
  }
  s.success_ratio = s.runs > 0 ? static_cast<double>(s.successes) / static_cast<double>(s.runs) : 0.0;
  for (std::size_t i = 0; i < kSequenceMarks.size(); ++i) {
    auto& m = s.marks[i];
    m.sequences = kSequenceMarks[i];
    m.reached = times[i].size();
    m.of_reached = quantiles(times[i]);
    m.rtd_median = rtd_median(times[i], s.runs);
  }
  s.with_chain_members = members.size();
  if (const auto q = quantiles(members)) s.median_chain_members = q->median;
  s.with_chain_complete = chain.size();
  if (const auto q = quantiles(chain)) s.median_chain_complete_s = q->median;
  return s;
}

nlohmann::json summary_json(const BatchSummary& s) {
  using nlohmann::json;
  const auto opt = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json j;
  j["runs"] = s.runs;
  j["successes"] = s.successes;
  j["success_ratio"] = s.success_ratio;
  json reached = json::object();
  json of_reached = json::object();
  for (const auto& m : s.marks) {
    const std::string n = std::to_string(m.sequences);
    j["median_time_to_" + n + "_s"] = opt(m.rtd_median);
    reached[n] = m.reached;
    if (m.of_reached) {
      const auto& q = *m.of_reached;
      of_reached[n] = {{"min", q.min}, {"q25", q.q25}, {"median", q.median}, {"q75", q.q75}, {"max", q.max}};
    } else {
      of_reached[n] = nullptr;
    }
  }
  j["median_chain_members"] = opt(s.median_chain_members);
  j["runs_with_chain_members"] = s.with_chain_members;
  j["median_chain_complete_s"] = opt(s.median_chain_complete_s);
  j["runs_reaching"] = std::move(reached);
  j["time_quantiles_of_reached_s"] = std::move(of_reached);
  return j;
}

namespace {
std::string fmt(double v, const char* f = "%.1f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string fmt_opt(const std::optional<double>& v, const char* f = "%.1f") { return v ? fmt(*v, f) : "-"; }
}  // namespace

void print_batch_summary(std::ostream& out, const BatchSummary& s, const std::string& title) {
  out << title << ": " << s.runs << " runs, " << s.successes << " successes, S_TC = " << fmt(s.success_ratio, "%.3f")
      << "\n";
  out << "  time to    reached     min      25%   median      75%      max   RTD 50% mark (all runs)\n";
  for (const auto& m : s.marks) {
    char head[64];
    std::snprintf(head, sizeof head, "  %2d seq.  %4llu/%-4llu", m.sequences, static_cast<unsigned long long>(m.reached),
                  static_cast<unsigned long long>(s.runs));
    out << head;
    if (m.of_reached) {
      const auto& q = *m.of_reached;
      char row[160];
      std::snprintf(row, sizeof row, " %8.1f %8.1f %8.1f %8.1f %8.1f", q.min, q.q25, q.median, q.q75, q.max);
      out << row;
    } else {
      out << "        -        -        -        -        -";
    }
    out << "   " << (m.rtd_median ? fmt(*m.rtd_median) + " s" : std::string("not reached by half the runs")) << "\n";
  }
  out << "  chain members: median " << fmt_opt(s.median_chain_members) << " (" << s.with_chain_members
      << " runs report it); chain closed in " << s.with_chain_complete << " runs, median "
      << fmt_opt(s.median_chain_complete_s) << " s\n";
}

}  // namespace tsswarm::app
