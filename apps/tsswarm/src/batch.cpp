#include "tsswarm/app/batch.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include "tsswarm/app/config_dump.hpp"
#include "tsswarm/app/progress.hpp"
#include "tsswarm/app/experiment_file.hpp"
#include "tsswarm/app/results.hpp"
#include "tsswarm/app/runner.hpp"
#include "tsswarm/hal/random_stream.hpp"

#ifndef TSSWARM_VERSION
#define TSSWARM_VERSION "unknown"
#endif

namespace tsswarm::app {

namespace {

using nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr int kFormatVersion = 1;
constexpr const char* kFormatName = "tsswarm-batch";

// --- reading the task_sequencing block leniently ---------------------------

std::optional<double> opt_number(const json& obj, const char* key) {
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_number()) return std::nullopt;
  const double v = it->get<double>();
  if (!std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> opt_int(const json& obj, const char* key) {
  const auto v = opt_number(obj, key);
  if (!v || *v != std::floor(*v) || std::fabs(*v) > 2e9) return std::nullopt;
  return static_cast<int>(*v);
}

std::optional<std::string> opt_string(const json& obj, const char* key) {
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_string()) return std::nullopt;
  return it->get<std::string>();
}

template <class T>
ojson or_null(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

// --- CSV fields -------------------------------------------------------------

std::string format_double(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string csv_quote(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos && (s.empty() || (s.front() != ' ' && s.back() != ' ')))
    return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Splits one CSV row; a field that was quoted keeps quoted = true.
struct CsvField {
  std::string text;
  bool quoted = false;
};
std::vector<CsvField> csv_split(std::string_view line) {
  std::vector<CsvField> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          fields.back().text += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        fields.back().text += c;
      }
    } else if (c == '"' && fields.back().text.empty()) {
      in_quotes = true;
      fields.back().quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else {
      fields.back().text += c;
    }
  }
  if (in_quotes) throw BatchError("unterminated quoted field");
  return fields;
}

template <class T>
T parse_number(const std::string& text, const char* column) {
  T v{};
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size())
    throw BatchError(std::string("column ") + column + ": '" + text + "' is not a number");
  return v;
}

// --- the record as JSON -----------------------------------------------------

std::uint64_t get_u64(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_unsigned())
    throw BatchError(std::string("field '") + key + "' is missing or not a non-negative integer");
  return it->get<std::uint64_t>();
}

// FNV-1a, 64 bit: a stable hash of the canonical identity text.
std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  if (j.is_object() && !j.empty()) {
    for (auto it = j.begin(); it != j.end(); ++it) flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else {
    out[prefix] = j;
  }
}

// --- writing ----------------------------------------------------------------

void write_all(int fd, const std::string& text, const std::filesystem::path& file) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write the results file " + file.string() + ": " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

class AppendFile {
 public:
  explicit AppendFile(const std::filesystem::path& file) : file_(file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open the results file " + file.string() + ": " + std::strerror(errno));
  }
  ~AppendFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  // One whole line per call, so an interruption leaves at most one partial
  // last line (which the reader drops).
  void line(const std::string& text) { write_all(fd_, text + "\n", file_); }

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

void write_sidecar(const std::filesystem::path& file, const json& header) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << header.dump() << "\n";
    out.close();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw std::runtime_error("cannot write " + file.string() + ": " + ec.message());
}


// The progress of a batch on stderr: a redrawn line on a terminal; plain
// lines at each tenth of the runs (and at least every 30 s) otherwise.
class BatchProgress {
 public:
  using Clock = std::chrono::steady_clock;
  BatchProgress(std::ostream* out, bool tty, std::string label, std::uint64_t total, std::uint64_t done,
                std::uint64_t successes)
      : out_(out), tty_(tty), label_(std::move(label)), total_(total), done_(done), successes_(successes),
        start_(Clock::now()), last_(start_) {
    next_tenth_ = total_ > 0 ? static_cast<int>(10 * done_ / total_) + 1 : 11;
  }
  void record(bool success) {
    ++done_;
    ++here_;
    successes_ += success ? 1 : 0;
    if (!out_) return;
    const auto now = Clock::now();
    const int tenth = static_cast<int>(10 * done_ / total_);
    const bool due = tty_ || tenth >= next_tenth_ || done_ == total_ ||
                     std::chrono::duration<double>(now - last_).count() >= kPlainPeriodS;
    if (!due) return;
    if (tenth >= next_tenth_) next_tenth_ = tenth + 1;
    last_ = now;
    const std::string line = batch_progress_line(done_, total_, successes_, here_,
                                                 std::chrono::duration<double>(now - start_).count());
    if (tty_) *out_ << "\r" << label_ << line << "\x1b[K" << std::flush;
    else *out_ << label_ << line << "\n" << std::flush;
    shown_ = true;
  }
  void finish() {
    if (out_ && tty_ && shown_) *out_ << "\n" << std::flush;
  }

 private:
  static constexpr double kPlainPeriodS = 30.0;
  std::ostream* out_;
  bool tty_;
  std::string label_;
  std::uint64_t total_, done_, successes_, here_ = 0;
  Clock::time_point start_, last_;
  int next_tenth_;
  bool shown_ = false;
};

// Thrown from the step hook to abandon a run.
struct Abandoned {};

}  // namespace

// --- records ----------------------------------------------------------------

const std::optional<double>& RunRecord::time_to(int n) const {
  switch (n) {
    case 1: return time_to_1_s;
    case 5: return time_to_5_s;
    case 10: return time_to_10_s;
    default: throw std::invalid_argument("time_to: n must be 1, 5 or 10");
  }
}

namespace {
template <class J>
void read_mark2(const J& j, RunRecord& r) {
  r.labelled_s = opt_number(j, "labelled_s");
  r.candidates_tested = opt_int(j, "candidates_tested");
  r.branch_contacts = opt_int(j, "branch_contacts");
  if (const auto it = j.find("branch_sizes"); it != j.end() && it->is_array()) {
    std::vector<int> v;
    for (const auto& x : *it)
      if (x.is_number_integer()) v.push_back(x.template get<int>());
    r.branch_sizes = v;
  }
}
}  // namespace

RunRecord record_from_results(std::uint64_t run, const json& results) {
  RunRecord r;
  r.run = run;
  if (const auto it = results.find("seed"); it != results.end() && it->is_number_unsigned())
    r.seed = it->get<std::uint64_t>();
  r.robots = opt_int(results, "robots").value_or(0);
  if (const auto it = results.find("arena"); it != results.end() && it->is_object())
    r.arena_side_m = opt_number(*it, "side_m").value_or(0.0);
  r.simulated_time_s = opt_number(results, "simulated_time_s").value_or(0.0);
  r.wall_time_s = opt_number(results, "wall_time_s").value_or(0.0);
  r.state_hash = opt_string(results, "state_hash").value_or("");

  const auto ts = results.find("task_sequencing");
  if (ts == results.end() || !ts->is_object()) {
    r.failure_cause = std::string(kNoTaskSequencing);
    return r;
  }
  r.variant = opt_string(*ts, "variant");
  r.m = opt_int(*ts, "m");
  if (const auto it = ts->find("success"); it != ts->end() && it->is_boolean()) r.success = it->get<bool>();
  r.sequences = opt_int(*ts, "sequences");
  r.time_to_1_s = opt_number(*ts, "time_to_1_s");
  r.time_to_5_s = opt_number(*ts, "time_to_5_s");
  r.time_to_10_s = opt_number(*ts, "time_to_10_s");
  r.chain_complete_s = opt_number(*ts, "chain_complete_s");
  r.chain_members = opt_int(*ts, "chain_members");
  r.failure_cause = opt_string(*ts, "failure_cause");
  if (const auto m2 = ts->find("mark2"); m2 != ts->end() && m2->is_object()) read_mark2(*m2, r);
  return r;
}

ojson record_json(const RunRecord& r) {
  ojson j;
  j["kind"] = "run";
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["robots"] = r.robots;
  j["arena_side_m"] = r.arena_side_m;
  j["m"] = or_null(r.m);
  j["success"] = r.success;
  j["sequences"] = or_null(r.sequences);
  j["time_to_1_s"] = or_null(r.time_to_1_s);
  j["time_to_5_s"] = or_null(r.time_to_5_s);
  j["time_to_10_s"] = or_null(r.time_to_10_s);
  j["chain_complete_s"] = or_null(r.chain_complete_s);
  j["chain_members"] = or_null(r.chain_members);
  j["failure_cause"] = or_null(r.failure_cause);
  j["simulated_time_s"] = r.simulated_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["variant"] = or_null(r.variant);
  j["state_hash"] = r.state_hash;
  j["point"] = or_null(r.point);
  j["setting"] = or_null(r.setting);
  if (r.variant && *r.variant == "mark2") {
    j["labelled_s"] = or_null(r.labelled_s);
    j["candidates_tested"] = or_null(r.candidates_tested);
    j["branch_sizes"] = r.branch_sizes ? ojson(*r.branch_sizes) : ojson(nullptr);
    j["branch_contacts"] = or_null(r.branch_contacts);
  }
  return j;
}

RunRecord record_from_json(const json& j) {
  if (!j.is_object()) throw BatchError("a record must be a JSON object");
  RunRecord r;
  r.run = get_u64(j, "run");
  r.seed = get_u64(j, "seed");
  r.robots = opt_int(j, "robots").value_or(0);
  r.arena_side_m = opt_number(j, "arena_side_m").value_or(0.0);
  r.variant = opt_string(j, "variant");
  r.m = opt_int(j, "m");
  if (const auto it = j.find("success"); it != j.end() && it->is_boolean()) r.success = it->get<bool>();
  r.sequences = opt_int(j, "sequences");
  r.time_to_1_s = opt_number(j, "time_to_1_s");
  r.time_to_5_s = opt_number(j, "time_to_5_s");
  r.time_to_10_s = opt_number(j, "time_to_10_s");
  r.chain_complete_s = opt_number(j, "chain_complete_s");
  r.chain_members = opt_int(j, "chain_members");
  r.failure_cause = opt_string(j, "failure_cause");
  r.simulated_time_s = opt_number(j, "simulated_time_s").value_or(0.0);
  r.wall_time_s = opt_number(j, "wall_time_s").value_or(0.0);
  r.state_hash = opt_string(j, "state_hash").value_or("");
  r.point = opt_string(j, "point");
  read_mark2(j, r);
  r.setting = opt_int(j, "setting");
  return r;
}

namespace {
constexpr std::array<std::string_view, 19> kColumns = {
    "run",          "seed",         "robots",          "arena_side_m",     "m",
    "success",      "sequences",    "time_to_1_s",     "time_to_5_s",      "time_to_10_s",
    "chain_complete_s", "chain_members", "failure_cause", "simulated_time_s", "wall_time_s",
    "variant",      "state_hash",   "point",           "setting"};
}  // namespace

std::span<const std::string_view> csv_columns() { return kColumns; }

std::string csv_header_line() {
  std::string s;
  for (const auto c : kColumns) {
    if (!s.empty()) s += ',';
    s += c;
  }
  return s;
}

std::string csv_line(const RunRecord& r) {
  const auto num = [](const std::optional<double>& v) { return v ? format_double(*v) : std::string(); };
  const auto integer = [](const std::optional<int>& v) { return v ? std::to_string(*v) : std::string(); };
  // A null string is an empty field; an empty string is "" (quoted).
  const auto text = [](const std::optional<std::string>& v) {
    if (!v) return std::string();
    if (v->empty()) return std::string("\"\"");
    return csv_quote(*v);
  };
  const std::array<std::string, kColumns.size()> f = {std::to_string(r.run),
                                                       std::to_string(r.seed),
                                                       std::to_string(r.robots),
                                                       format_double(r.arena_side_m),
                                                       integer(r.m),
                                                       r.success ? "true" : "false",
                                                       integer(r.sequences),
                                                       num(r.time_to_1_s),
                                                       num(r.time_to_5_s),
                                                       num(r.time_to_10_s),
                                                       num(r.chain_complete_s),
                                                       integer(r.chain_members),
                                                       text(r.failure_cause),
                                                       format_double(r.simulated_time_s),
                                                       format_double(r.wall_time_s),
                                                       text(r.variant),
                                                       csv_quote(r.state_hash),
                                                       text(r.point),
                                                       integer(r.setting)};
  std::string s;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i > 0) s += ',';
    s += f[i];
  }
  return s;
}

RunRecord record_from_csv(std::string_view line) {
  const auto f = csv_split(line);
  if (f.size() != kColumns.size())
    throw BatchError("expected " + std::to_string(kColumns.size()) + " columns, found " + std::to_string(f.size()));
  const auto col = [&](std::size_t i) -> const CsvField& { return f[i]; };
  const auto opt_d = [&](std::size_t i) -> std::optional<double> {
    if (col(i).text.empty()) return std::nullopt;
    return parse_number<double>(col(i).text, kColumns[i].data());
  };
  const auto opt_i = [&](std::size_t i) -> std::optional<int> {
    if (col(i).text.empty()) return std::nullopt;
    return parse_number<int>(col(i).text, kColumns[i].data());
  };
  const auto opt_s = [&](std::size_t i) -> std::optional<std::string> {
    if (col(i).text.empty() && !col(i).quoted) return std::nullopt;
    return col(i).text;
  };
  RunRecord r;
  r.run = parse_number<std::uint64_t>(col(0).text, "run");
  r.seed = parse_number<std::uint64_t>(col(1).text, "seed");
  r.robots = parse_number<int>(col(2).text, "robots");
  r.arena_side_m = parse_number<double>(col(3).text, "arena_side_m");
  r.m = opt_i(4);
  if (col(5).text != "true" && col(5).text != "false") throw BatchError("column success: expected true or false");
  r.success = col(5).text == "true";
  r.sequences = opt_i(6);
  r.time_to_1_s = opt_d(7);
  r.time_to_5_s = opt_d(8);
  r.time_to_10_s = opt_d(9);
  r.chain_complete_s = opt_d(10);
  r.chain_members = opt_i(11);
  r.failure_cause = opt_s(12);
  r.simulated_time_s = parse_number<double>(col(13).text, "simulated_time_s");
  r.wall_time_s = parse_number<double>(col(14).text, "wall_time_s");
  r.variant = opt_s(15);
  r.state_hash = col(16).text;
  r.point = opt_s(17);
  r.setting = opt_i(18);
  return r;
}

ResultsFormat results_format(const std::filesystem::path& file) {
  return file.extension() == ".csv" ? ResultsFormat::csv : ResultsFormat::jsonl;
}

std::filesystem::path csv_header_sidecar(const std::filesystem::path& csv_file) {
  return csv_file.string() + ".header.json";
}

// --- header -----------------------------------------------------------------

json batch_header(const Experiment& e, std::uint64_t batch_seed, const std::optional<std::string>& point,
                  const std::optional<int>& setting) {
  json config = config_json(e);
  config["swarm"].erase("seed");
  config["swarm"].erase("threads");
  json identity = {{"format_version", kFormatVersion},
                   {"batch_seed", batch_seed},
                   {"point", point ? json(*point) : json(nullptr)},
                   {"setting", setting ? json(*setting) : json(nullptr)},
                   {"config", config}};
  json h = identity;
  h["kind"] = "header";
  h["format"] = kFormatName;
  h["tsswarm_version"] = TSSWARM_VERSION;
  h["name"] = e.name;
  h["source"] = e.source;
  h["config_hash"] = hash_hex(fnv1a(identity.dump()));
  return h;
}

std::string header_mismatch(const json& existing, const json& current) {
  if (!existing.is_object()) return "the header record is not a JSON object";
  if (existing.value("format", std::string()) != kFormatName) return "the header's format is not " + std::string(kFormatName);
  // Everything that identifies the batch, key by key, so the message can name
  // the first that differs.
  std::map<std::string, json> a, b;
  for (const char* k : {"format_version", "batch_seed", "point", "setting", "config"}) {
    flatten(existing.contains(k) ? existing[k] : json("(absent)"), k, a);
    flatten(current.contains(k) ? current[k] : json("(absent)"), k, b);
  }
  std::set<std::string> keys;
  for (const auto& [k, v] : a) keys.insert(k);
  for (const auto& [k, v] : b) keys.insert(k);
  for (const auto& k : keys) {
    const auto ia = a.find(k), ib = b.find(k);
    const std::string va = ia == a.end() ? "absent" : ia->second.dump();
    const std::string vb = ib == b.end() ? "absent" : ib->second.dump();
    if (ia == a.end() || ib == b.end() || ia->second != ib->second)
      return k + " is " + va + " in the file, " + vb + " here";
  }
  return "";
}

// --- reading a results file -------------------------------------------------

ResultsFileContents read_results_file(const std::filesystem::path& file) {
  ResultsFileContents c;
  const bool csv = results_format(file) == ResultsFormat::csv;
  if (csv) {
    const auto side = csv_header_sidecar(file);
    if (std::filesystem::exists(side)) {
      std::ifstream in(side, std::ios::binary);
      try {
        c.header = json::parse(in);
      } catch (const json::parse_error& e) {
        throw BatchError(side.string() + ": not a JSON header record: " + e.what());
      }
    }
  }
  if (!std::filesystem::exists(file)) return c;
  if (std::filesystem::is_directory(file)) throw BatchError(file.string() + " is a directory, not a results file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BatchError("cannot read the results file " + file.string());
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();

  struct Line {
    std::string_view text;
    std::size_t end;  // offset just past its newline
    int number;
  };
  std::vector<Line> lines;
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    ++number;
    if (nl == std::string::npos) {
      c.warnings.push_back(file.string() + ": line " + std::to_string(number) +
                           " is incomplete (an interrupted write); it is dropped and its run will be run again");
      break;
    }
    lines.push_back({std::string_view(text).substr(pos, nl - pos), nl + 1, number});
    pos = nl + 1;
  }

  std::set<std::uint64_t> seen;
  const auto fail = [&](const Line& l, const std::string& why) {
    throw BatchError(file.string() + ":" + std::to_string(l.number) + ": " + why);
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    const bool last = i + 1 == lines.size();
    if (l.text.empty()) {
      c.valid_bytes = l.end;
      continue;
    }
    std::optional<RunRecord> rec;
    try {
      if (csv) {
        if (!c.had_csv_columns) {
          if (l.text != csv_header_line())
            fail(l, "not the CSV column line of a tsswarm batch (expected \"" + csv_header_line() + "\")");
          c.had_csv_columns = true;
        } else {
          rec = record_from_csv(l.text);
        }
      } else {
        json j;
        try {
          j = json::parse(l.text);
        } catch (const json::parse_error&) {
          throw BatchError("not a JSON record");
        }
        const std::string kind = j.is_object() ? j.value("kind", std::string()) : std::string();
        if (kind == "header") {
          if (c.header || !c.records.empty()) fail(l, "a header record after the first line");
          c.header = std::move(j);
        } else if (kind == "run") {
          rec = record_from_json(j);
        } else {
          throw BatchError("not a tsswarm batch record (no \"kind\": \"header\" or \"run\")");
        }
      }
    } catch (const BatchError& e) {
      if (!last) fail(l, e.what());
      c.warnings.push_back(file.string() + ":" + std::to_string(l.number) + ": the last line is damaged (" + e.what() +
                           "); it is dropped and its run will be run again");
      break;
    }
    c.valid_bytes = l.end;
    if (!rec) continue;
    if (!seen.insert(rec->run).second) {
      c.warnings.push_back(file.string() + ":" + std::to_string(l.number) + ": run " + std::to_string(rec->run) +
                           " is recorded again; the first record is kept");
      continue;
    }
    c.records.push_back(std::move(*rec));
  }
  return c;
}

// --- progress ---------------------------------------------------------------

std::string batch_progress_line(std::uint64_t done, std::uint64_t total, std::uint64_t successes,
                                std::uint64_t done_here, double elapsed_s) {
  const double eta = done_here > 0 && elapsed_s >= 0
                         ? elapsed_s * static_cast<double>(total - std::min(done, total)) / static_cast<double>(done_here)
                         : -1.0;
  char buf[200];
  std::snprintf(buf, sizeof buf, "runs %llu/%llu  successes %llu  elapsed %s  ETA %s",
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                static_cast<unsigned long long>(successes), hms(elapsed_s).c_str(),
                done >= total ? "0:00:00" : hms(eta).c_str());
  return buf;
}

// --- running ----------------------------------------------------------------

std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t run) { return hal::derive_seed(batch_seed, run); }

Experiment run_experiment_for(const Experiment& base, std::uint64_t batch_seed, std::uint64_t run) {
  Experiment e = base;
  e.world.seed = run_seed(batch_seed, run);
  e.world.threads = 1;
  e.output.quiet = true;
  return e;
}

std::filesystem::path default_batch_results(const Experiment& e, std::uint64_t batch_seed) {
  return e.output.dir / (e.name + "-batch-" + std::to_string(batch_seed) + ".jsonl");
}

BatchOutcome run_batch(const Experiment& base, const BatchOptions& o) {
  if (o.runs < 1) throw BatchError("the number of runs must be at least 1");
  validate_experiment(base);
  const auto& file = o.results;
  if (file.empty()) throw BatchError("no results file given");
  const bool csv = results_format(file) == ResultsFormat::csv;
  const json header = batch_header(base, o.seed, o.point, o.setting);

  ResultsFileContents existing = read_results_file(file);
  BatchOutcome out;
  out.warnings = existing.warnings;
  if (existing.header) {
    const std::string why = header_mismatch(*existing.header, header);
    if (!why.empty())
      throw BatchError((csv ? csv_header_sidecar(file) : file).string() + " was made by a different batch: " + why +
                       "; give another results file (--results) or delete this one");
  } else if (!existing.records.empty()) {
    throw BatchError(file.string() + " holds run records but no header record" +
                     (csv ? " (its sidecar " + csv_header_sidecar(file).string() + " is missing)" : std::string()) +
                     ", so it cannot be checked against this batch");
  }

  // Drop an interrupted last line before appending.
  const auto parent = file.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec || !std::filesystem::is_directory(parent))
      throw std::runtime_error("cannot create the directory " + parent.string());
  }
  if (std::filesystem::exists(file) && std::filesystem::file_size(file) > existing.valid_bytes)
    std::filesystem::resize_file(file, existing.valid_bytes);

  AppendFile sink(file);
  if (!existing.header) {
    if (csv) write_sidecar(csv_header_sidecar(file), header);
    else sink.line(header.dump());
  }
  if (csv && !existing.had_csv_columns) sink.line(csv_header_line());

  std::vector<bool> done(o.runs, false);
  std::uint64_t successes = 0;
  std::uint64_t beyond = 0;
  for (const auto& r : existing.records) {
    if (r.run >= o.runs) {
      ++beyond;
      continue;
    }
    done[r.run] = true;
    successes += r.success ? 1 : 0;
    out.records.push_back(r);
  }
  out.reused = out.records.size();
  if (beyond > 0)
    out.warnings.push_back(file.string() + " also holds " + std::to_string(beyond) + " run(s) with an index >= " +
                           std::to_string(o.runs) + "; they are kept in the file but not counted here");
  if (o.progress)
    for (const auto& w : out.warnings) *o.progress << "tsswarm: warning: " << w << "\n";

  std::vector<std::uint64_t> pending;
  for (std::uint64_t i = 0; i < o.runs; ++i)
    if (!done[i]) pending.push_back(i);

  unsigned jobs = o.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : o.jobs;
  jobs = static_cast<unsigned>(std::min<std::uint64_t>(jobs, std::max<std::uint64_t>(pending.size(), 1)));
  if (o.progress && !pending.empty())
    *o.progress << o.label << base.name << ": " << pending.size() << " of " << o.runs << " runs to do"
                << (out.reused ? " (" + std::to_string(out.reused) + " already in " + file.string() + ")" : std::string())
                << ", " << jobs << " at a time\n"
                << std::flush;

  BatchProgress progress(o.progress, o.progress_tty, o.label, o.runs, out.reused, successes);
  std::mutex mu;  // the file, out.records, progress, first_error
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first_error;
  const auto cancelled = [&] { return failed.load() || (o.cancel && o.cancel->load()); };

  const auto worker = [&] {
    std::ostream null_stream(nullptr);
    RunOptions ro;
    ro.write_outputs = false;
    ro.on_step = [&](const sim::World&) {
      if (cancelled()) throw Abandoned{};
    };
    while (!cancelled()) {
      const std::size_t k = next.fetch_add(1);
      if (k >= pending.size()) break;
      const std::uint64_t run = pending[k];
      try {
        const RunOutcome res = run_experiment(run_experiment_for(base, o.seed, run), null_stream, false, ro);
        RunRecord rec = record_from_results(run, res.results);
        rec.point = o.point;
        rec.setting = o.setting;
        const std::lock_guard lock(mu);
        if (failed) break;
        if (csv) sink.line(csv_line(rec));
        else sink.line(record_json(rec).dump());
        out.records.push_back(rec);
        ++out.ran;
        progress.record(rec.success);
        if (o.on_record) o.on_record(rec);
      } catch (const Abandoned&) {
        break;
      } catch (...) {
        const std::lock_guard lock(mu);
        if (!first_error) first_error = std::current_exception();
        failed = true;
        break;
      }
    }
  };

  if (!pending.empty()) {
    std::vector<std::thread> threads;
    threads.reserve(jobs);
    for (unsigned t = 1; t < jobs; ++t) threads.emplace_back(worker);
    worker();
    for (auto& t : threads) t.join();
  }
  progress.finish();
  if (first_error) std::rethrow_exception(first_error);

  std::sort(out.records.begin(), out.records.end(), [](const RunRecord& a, const RunRecord& b) { return a.run < b.run; });
  out.interrupted = out.records.size() < o.runs;
  return out;
}

}  // namespace tsswarm::app
