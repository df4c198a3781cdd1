#include "tsswarm/app/experiment_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "toml_value.hpp"
#include "tsswarm/app/config_keys.hpp"
#include "tsswarm/experiment/task_draw.hpp"

namespace tsswarm::app {

namespace {

using detail::region_origin;

std::string origin_of(const toml::node& n) { return region_origin(n.source()); }

// Levenshtein distance, for "did you mean" hints.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The names allowed directly inside table `prefix` ("" = top level).
std::vector<std::string> names_in(const std::string& prefix) {
  std::vector<std::string> out;
  const std::string p = prefix.empty() ? "" : prefix + ".";
  for (const auto& k : config_keys()) {
    const std::string_view key = k.key;
    if (!key.starts_with(p)) continue;
    const std::string_view rest = key.substr(p.size());
    if (rest.find('.') == std::string_view::npos) out.emplace_back(rest);
  }
  if (prefix.empty())
    for (const auto t : config_tables()) {
      std::string shown = "[";  // built piecewise: GCC 12 -Wrestrict misfires on "[" + s
      shown += t;
      shown += ']';
      out.push_back(std::move(shown));
    }
  if (prefix == "ground") out.emplace_back("[[patch]]");
  return out;
}

std::string unknown_message(const std::string& what, const std::string& name, const std::string& prefix) {
  const auto known = names_in(prefix);
  std::string best;
  std::size_t best_d = 3;
  for (const auto& k : known) {
    std::string bare = k;
    bare.erase(std::remove(bare.begin(), bare.end(), '['), bare.end());
    bare.erase(std::remove(bare.begin(), bare.end(), ']'), bare.end());
    const std::size_t d = edit_distance(name, bare);
    if (d < best_d) {
      best_d = d;
      best = bare;
    }
  }
  std::string msg = "unknown " + what;
  if (!best.empty()) msg += " (did you mean '" + best + "'?)";
  msg += "; known " + (prefix.empty() ? std::string("at the top level") : "in [" + prefix + "]") + ": ";
  for (std::size_t i = 0; i < known.size(); ++i) msg += (i ? ", " : "") + known[i];
  return msg;
}

[[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& msg) {
  throw ExperimentError(region_origin(r), key, msg);
}

void parse_patches(Experiment& e, const toml::node& n) {
  const std::string key = "ground.patch";
  const auto* arr = n.as_array();
  if (!arr || !arr->is_array_of_tables())
    fail_at(n.source(), key, "expected an array of tables (write each patch as [[ground.patch]]), got " +
                                 detail::describe_node(n));
  e.world.ground.patches.clear();
  e.origins[key] = origin_of(n);
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const auto& t = *(*arr)[i].as_table();
    const std::string pk = key + "[" + std::to_string(i) + "]";
    e.origins[pk] = origin_of(t);
    sim::FloorPatch p;
    bool has_radius = false, has_reflectance = false;
    for (auto&& [k, v] : t) {
      const std::string name(k.str());
      const std::string full = pk + "." + name;
      double* dst = name == "x_m"           ? &p.x_m
                    : name == "y_m"         ? &p.y_m
                    : name == "radius_m"    ? &p.radius_m
                    : name == "reflectance" ? &p.reflectance
                                            : nullptr;
      if (!dst) {
        std::string known;
        for (const auto pkn : patch_keys()) known += (known.empty() ? "" : ", ") + std::string(pkn);
        fail_at(k.source(), full, "unknown key; known in [[ground.patch]]: " + known);
      }
      double x = 0;
      if (v.is_integer()) x = static_cast<double>(v.as_integer()->get());
      else if (v.is_floating_point()) x = v.as_floating_point()->get();
      else fail_at(v.source(), full, "expected a number, got " + detail::describe_node(v));
      if (!std::isfinite(x)) fail_at(v.source(), full, "must be a finite number");
      if (name == "radius_m" && !(x > 0)) fail_at(v.source(), full, "must be greater than 0 m");
      if (name == "reflectance" && (x < 0 || x > 1))
        fail_at(v.source(), full, "must be between 0 (black) and 1 (white)");
      has_radius |= name == "radius_m";
      has_reflectance |= name == "reflectance";
      *dst = x;
      e.origins[full] = origin_of(v);
    }
    if (!has_radius) fail_at(t.source(), pk + ".radius_m", "missing: every [[ground.patch]] needs radius_m");
    if (!has_reflectance)
      fail_at(t.source(), pk + ".reflectance", "missing: every [[ground.patch]] needs reflectance");
    e.world.ground.patches.push_back(p);
  }
}

void parse_table(Experiment& e, const toml::table& table, const std::string& prefix) {
  for (auto&& [k, v] : table) {
    const std::string name(k.str());
    const std::string full = prefix.empty() ? name : prefix + "." + name;
    if (prefix.empty() && std::find(config_tables().begin(), config_tables().end(), name) != config_tables().end()) {
      if (!v.is_table()) fail_at(v.source(), full, "expected a table, got " + detail::describe_node(v));
      e.origins[full] = origin_of(v);
      parse_table(e, *v.as_table(), full);
      continue;
    }
    if (full == "ground.patch") {
      parse_patches(e, v);
      continue;
    }
    if (const KeySpec* spec = find_key(full)) {
      detail::apply_node(e, *spec, v, origin_of);
      continue;
    }
    if (v.is_table()) fail_at(k.source(), full, unknown_message("table [" + full + "]", name, prefix));
    fail_at(k.source(), full, unknown_message("key '" + full + "'", name, prefix));
  }
}

// The text after "KEY: " in a ConfigError's what().
std::string config_message(const sim::ConfigError& err) {
  const std::string w = err.what();
  const std::string p = err.key() + ": ";
  return w.starts_with(p) ? w.substr(p.size()) : w;
}

}  // namespace

Experiment parse_experiment_text(std::string_view toml_text, const std::string& source_name) {
  Experiment e;
  e.source = source_name;
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& err) {
    throw ExperimentError(region_origin(err.source()), "", "invalid TOML: " + std::string(err.description()));
  }
  parse_table(e, root, "");
  return e;
}

Experiment parse_experiment_file(const std::filesystem::path& path) {
  const std::string shown = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ExperimentError(shown, "",
                          std::filesystem::exists(path, ec) ? "not a regular file" : "no such experiment file");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw ExperimentError(shown, "", "cannot read the experiment file");
  Experiment e = parse_experiment_text(text.str(), shown);
  // The file's stem names the experiment unless the file says otherwise.
  Experiment scratch;
  const std::string stem = path.stem().string();
  if (!e.origins.contains("name") && set_value(scratch, *find_key("name"), KeyValue{stem}).empty()) e.name = stem;
  return e;
}

ExperimentError locate(const Experiment& e, const sim::ConfigError& err) {
  const std::string source = e.source.empty() ? std::string("<experiment>") : e.source;
  const std::string& key = err.key();
  std::string msg = config_message(err);
  if (auto it = e.origins.find(key); it != e.origins.end()) return {it->second, key, msg};
  if (find_key(key)) return {source, key, msg + " (this is the default value: the file does not set it)"};
  // An element or a part of a key: use the nearest enclosing key that was set.
  std::string k = key;
  while (!k.empty()) {
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) break;
    k.resize(cut);
    if (auto it = e.origins.find(k); it != e.origins.end()) return {it->second, key, msg};
  }
  return {source, key, msg};
}

namespace {

// The keys that only make sense together: the TAM experiment, the number of
// TAMs, the TAM colours and the controller.
void validate_tam_experiment(const Experiment& e) {
  const auto fail = [&e](const std::string& key, const std::string& msg) {
    throw locate(e, sim::ConfigError(key, msg));
  };
  const std::string& variant = e.experiment_variant;
  for (const char* v : {"mark1", "mark2"})
    if (e.controller_type == v && variant != v)
      fail("controller.type", std::string("\"") + v + "\" needs experiment.variant = \"" + v +
                                  "\": the robots learn the sequence from the TAMs' feedback (experiment.variant is \"" +
                                  variant + "\")");
  if (variant != "mark1" && variant != "mark2") return;
  const int m = tam_count(e);
  const std::string got = std::to_string(m) + " TAM" + (m == 1 ? "" : "s") +
                          (e.world.arena.tams < 0 ? " (-1 = sides / 2)" : "");
  if (variant == "mark2" && (m < 3 || m > 4))
    fail("arena.tams", "experiment.variant = \"mark2\" sequences 3 or 4 tasks, one per TAM (the Mark II link "
                       "message tells 4 branches apart); got " + got);
  if (m < kMinSequencingTasks || m > kMaxSequencingTasks)
    fail("arena.tams", "experiment.variant = \"" + variant + "\" sequences " + std::to_string(kMinSequencingTasks) + " to " +
                           std::to_string(kMaxSequencingTasks) + " tasks, one per TAM; got " + got);
  if (m > experiment::kMaxTasks) {
    std::string names;
    for (const auto c : experiment::kTaskColours) names += (names.empty() ? "" : ", ") + std::string(hal::colour_name(c));
    fail("arena.tams", "experiment.variant = \"" + variant + "\" gives each TAM its own task colour and there are only " +
                           std::to_string(experiment::kMaxTasks) + " (" + names + "): at most " +
                           std::to_string(experiment::kMaxTasks) + " TAMs for now; got " + got);
  }
  if (!e.world.tam_colours.empty())
    fail("tam_colours",
         "must be left empty with experiment.variant = \"" + variant + "\": the experiment draws the TAMs' colours from "
         "the seed");
}

}  // namespace

void validate_experiment(const Experiment& e) {
  try {
    sim::validate(e.world);
  } catch (const sim::ConfigError& err) {
    throw locate(e, err);
  }
  validate_tam_experiment(e);
}

std::unique_ptr<sim::World> build_world(const Experiment& e) {
  try {
    return std::make_unique<sim::World>(e.world);
  } catch (const sim::ConfigError& err) {
    throw locate(e, err);
  }
}

}  // namespace tsswarm::app
