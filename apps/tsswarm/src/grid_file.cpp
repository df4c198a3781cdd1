#include "tsswarm/app/grid_file.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "toml_value.hpp"
#include "tsswarm/app/experiment_file.hpp"

namespace tsswarm::app {

namespace {

using detail::describe_node;
using detail::region_origin;

[[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& msg) {
  throw ExperimentError(region_origin(r), key, msg);
}

bool usable_name(const std::string& s) {
  if (s.empty() || s.size() > 100 || s.front() == '.') return false;
  for (const char c : s)
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
          c == '.'))
      return false;
  return true;
}

std::uint64_t positive_count(const toml::node& n, const std::string& key, std::int64_t min) {
  const auto* v = n.as_integer();
  if (!v) fail_at(n.source(), key, "expected an integer, got " + describe_node(n));
  if (v->get() < min) fail_at(n.source(), key, "must be at least " + std::to_string(min));
  return static_cast<std::uint64_t>(v->get());
}

std::string text_of(const toml::node& n, const std::string& key) {
  const auto* v = n.as_string();
  if (!v) fail_at(n.source(), key, "expected a string, got " + describe_node(n));
  return v->get();
}

GridPoint parse_point(const toml::table& t, std::size_t index) {
  GridPoint p;
  p.where = region_origin(t.source());
  const std::string pk = "point[" + std::to_string(index) + "]";
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    const std::string full = pk + "." + key;
    if (key == "name") {
      p.name = text_of(v, full);
      if (!usable_name(p.name))
        fail_at(v.source(), full, "a point name names its results file: 1-100 of A-Z a-z 0-9 _ - ., not starting with '.'");
    } else if (key == "setting") {
      p.setting = static_cast<int>(positive_count(v, full, 0));
    } else if (key == "runs") {
      p.runs = positive_count(v, full, 1);
    } else if (key == "set") {
      const auto* a = v.as_array();
      if (!a) fail_at(v.source(), full, "expected an array of \"KEY=VALUE\" strings, got " + describe_node(v));
      for (const auto& el : *a) {
        const std::string s = text_of(el, full);
        Override o;
        try {
          o = parse_set(s);
        } catch (const ExperimentError& e) {
          fail_at(el.source(), full, "\"" + s + "\": " + e.message());
        }
        o.option = region_origin(el.source());
        p.overrides.push_back(std::move(o));
      }
    } else {
      fail_at(k.source(), full, "unknown key; a [[point]] has name, setting, runs and set");
    }
  }
  if (p.name.empty()) fail_at(t.source(), pk + ".name", "missing: every [[point]] needs a name");
  return p;
}

}  // namespace

GridSpec parse_grid_text(std::string_view text, const std::string& source_name, const std::filesystem::path& dir) {
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& err) {
    throw ExperimentError(region_origin(err.source()), "", "invalid TOML: " + std::string(err.description()));
  }
  GridSpec g;
  g.file = source_name;
  g.name = std::filesystem::path(source_name).stem().string();
  if (!usable_name(g.name)) g.name = "grid";
  bool has_base = false;
  std::set<std::string> names;
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    if (key == "base") {
      const std::filesystem::path b = text_of(v, key);
      if (b.empty()) fail_at(v.source(), key, "must name the base experiment file");
      g.base = b.is_absolute() ? b : dir / b;
      has_base = true;
    } else if (key == "name") {
      g.name = text_of(v, key);
      if (!usable_name(g.name))
        fail_at(v.source(), key, "names the output folder: 1-100 of A-Z a-z 0-9 _ - ., not starting with '.'");
    } else if (key == "description") {
      text_of(v, key);
    } else if (key == "runs") {
      g.runs = positive_count(v, key, 1);
    } else if (key == "seed") {
      g.seed = positive_count(v, key, 0);
    } else if (key == "point") {
      const auto* a = v.as_array();
      if (!a || !a->is_array_of_tables())
        fail_at(v.source(), key, "expected an array of tables (write each point as [[point]])");
      std::size_t i = 0;
      for (const auto& el : *a) {
        GridPoint p = parse_point(*el.as_table(), i++);
        if (!names.insert(p.name).second)
          fail_at(el.source(), "point.name", "the point name \"" + p.name + "\" is used twice");
        g.points.push_back(std::move(p));
      }
    } else {
      fail_at(k.source(), key, "unknown key; a grid file has base, name, description, runs, seed and [[point]] tables");
    }
  }
  if (!has_base) throw ExperimentError(source_name, "base", "missing: the grid needs a base experiment file");
  if (g.points.empty()) throw ExperimentError(source_name, "point", "missing: the grid has no [[point]]");
  return g;
}

GridSpec parse_grid_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw ExperimentError(path.string(), "", "cannot read the grid file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_grid_text(s.str(), path.string(), path.parent_path());
}

Experiment point_experiment(const GridSpec& grid, const GridPoint& point) {
  Experiment e = parse_experiment_file(grid.base);
  apply_overrides(e, point.overrides);
  validate_experiment(e);
  return e;
}

std::filesystem::path grid_out_dir(const GridSpec& grid, const GridOptions& o) {
  return o.out_dir.empty() ? std::filesystem::path("out") / grid.name : o.out_dir;
}

std::vector<GridPointResult> run_grid(const GridSpec& grid, const GridOptions& o) {
  std::vector<const GridPoint*> chosen;
  for (const auto& name : o.only) {
    const GridPoint* found = nullptr;
    for (const auto& p : grid.points)
      if (p.name == name) found = &p;
    if (!found) {
      std::string all;
      for (const auto& p : grid.points) {
        if (!all.empty()) all += ", ";
        all += p.name;
      }
      throw ExperimentError("--only " + name, "", "the grid " + grid.file.string() + " has no such point (points: " + all + ")");
    }
    chosen.push_back(found);
  }
  if (o.only.empty())
    for (const auto& p : grid.points) chosen.push_back(&p);

  // Check every point before running any.
  std::vector<Experiment> experiments;
  for (const auto* p : chosen) experiments.push_back(point_experiment(grid, *p));

  const auto dir = grid_out_dir(grid, o);
  std::vector<GridPointResult> results;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    if (o.cancel && o.cancel->load()) break;
    const GridPoint& p = *chosen[i];
    const Experiment& e = experiments[i];
    BatchOptions bo;
    bo.runs = o.runs.value_or(p.runs.value_or(grid.runs.value_or(kDefaultGridRuns)));
    bo.seed = o.seed.value_or(grid.seed.value_or(e.world.seed));
    bo.jobs = o.jobs;
    bo.results = dir / (p.name + ".jsonl");
    bo.point = p.name;
    bo.setting = p.setting;
    bo.label = "[" + p.name + "] ";
    bo.progress = o.progress;
    bo.progress_tty = o.progress_tty;
    bo.cancel = o.cancel;
    const BatchOutcome out = run_batch(e, bo);
    GridPointResult r;
    r.name = p.name;
    r.setting = p.setting;
    r.robots = e.world.robots;
    r.arena_side_m = e.world.arena.side_m;
    r.duration_s = e.duration_s;
    r.results = bo.results;
    r.summary = summarize(out.records);
    r.interrupted = out.interrupted;
    if (o.on_point) o.on_point(r, out);
    results.push_back(std::move(r));
    if (out.interrupted) break;
  }
  return results;
}

namespace {
std::string opt_s(const std::optional<double>& v, const char* f = "%.1f") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}
}  // namespace

std::string grid_point_line(const GridPointResult& r) {
  const auto& s = r.summary;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: setting %s, %d robots, side %.3f m, cap %.0f s: %llu runs, %llu successes, S_TC %.3f; "
                "median time to 1/5/10 sequences %s / %s / %s s; median chain members %s%s",
                r.name.c_str(), r.setting ? std::to_string(*r.setting).c_str() : "-", r.robots, r.arena_side_m,
                r.duration_s, static_cast<unsigned long long>(s.runs), static_cast<unsigned long long>(s.successes),
                s.success_ratio, opt_s(s.marks[0].rtd_median).c_str(), opt_s(s.marks[1].rtd_median).c_str(),
                opt_s(s.marks[2].rtd_median).c_str(), opt_s(s.median_chain_members).c_str(),
                r.interrupted ? " (interrupted)" : "");
  return buf;
}

void print_grid_table(std::ostream& out, const std::vector<GridPointResult>& results) {
  std::size_t w = 5;
  for (const auto& r : results) w = std::max(w, r.name.size());
  char buf[512];
  std::snprintf(buf, sizeof buf, "%-*s %7s %6s %7s %8s %5s %5s %6s %8s %8s %8s %7s\n", static_cast<int>(w), "point",
                "setting", "robots", "side_m", "cap_s", "runs", "succ", "S_TC", "med_t1", "med_t5", "med_t10",
                "members");
  out << buf;
  for (const auto& r : results) {
    const auto& s = r.summary;
    std::snprintf(buf, sizeof buf, "%-*s %7s %6d %7.3f %8.0f %5llu %5llu %6.3f %8s %8s %8s %7s%s\n",
                  static_cast<int>(w), r.name.c_str(), r.setting ? std::to_string(*r.setting).c_str() : "-", r.robots,
                  r.arena_side_m, r.duration_s, static_cast<unsigned long long>(s.runs),
                  static_cast<unsigned long long>(s.successes), s.success_ratio, opt_s(s.marks[0].rtd_median).c_str(),
                  opt_s(s.marks[1].rtd_median).c_str(), opt_s(s.marks[2].rtd_median).c_str(),
                  opt_s(s.median_chain_members).c_str(), r.interrupted ? "  (interrupted)" : "");
    out << buf;
  }
}

}  // namespace tsswarm::app
