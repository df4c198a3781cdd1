#pragma once
// The lab notebook: one JSON object per line (JSON Lines), appended and
// flushed line by line, so that a crash loses at most the line being written.
// The first line is the header ({"kind":"header", "format":
// "tsswarm-coordinator-notebook", ...}); every other line is an event
// ({"kind":"event", "event": NAME, "clock_s", "wall_s", ...}).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tsswarm::coordinator {

inline constexpr const char* kNotebookFormat = "tsswarm-coordinator-notebook";
inline constexpr int kNotebookVersion = 1;

struct NotebookError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Notebook {
 public:
  // Opens `path` for appending (creating its folder). Throws NotebookError.
  explicit Notebook(std::filesystem::path path);
  void append(const nlohmann::json& line);
  const std::filesystem::path& path() const { return path_; }
  std::size_t lines_written() const { return lines_; }

  // Reads a notebook. A cut last line (a crash while writing) is dropped and
  // `warning` says so; a damaged line elsewhere throws NotebookError naming
  // the file and line. A missing file gives no lines.
  static std::vector<nlohmann::json> read(const std::filesystem::path& path, std::string* warning = nullptr);
  // Cuts a damaged last line off the file (before appending to it).
  static void truncate_damaged_tail(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  std::size_t lines_ = 0;
};

}  // namespace tsswarm::coordinator
