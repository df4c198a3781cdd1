#include "tsswarm/coordinator/notebook.hpp"

#include <sstream>

namespace tsswarm::coordinator {

Notebook::Notebook(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  out_.open(path_, std::ios::binary | std::ios::app);
  if (!out_) throw NotebookError(path_.string() + ": cannot open the notebook for writing");
}

void Notebook::append(const nlohmann::json& line) {
  out_ << line.dump() << '\n';
  out_.flush();
  if (!out_) throw NotebookError(path_.string() + ": writing the notebook failed (disk full?)");
  ++lines_;
}

std::vector<nlohmann::json> Notebook::read(const std::filesystem::path& path, std::string* warning) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::size_t pos = 0;
  int number = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const bool last = nl == std::string::npos;
    const std::string line = text.substr(pos, last ? std::string::npos : nl - pos);
    pos = last ? text.size() : nl + 1;
    ++number;
    if (line.empty()) continue;
    const auto cut = [&] {
      if (warning)
        *warning = path.string() + ":" + std::to_string(number) +
                   ": the last line is incomplete (the coordinator stopped while writing it); it is left out";
    };
    if (last) {
      cut();
      break;
    }
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const nlohmann::json::exception& e) {
      if (pos >= text.size()) {
        cut();
        break;
      }
      throw NotebookError(path.string() + ":" + std::to_string(number) + ": not a JSON line (" + e.what() + ")");
    }
  }
  return out;
}

void Notebook::truncate_damaged_tail(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size == 0) return;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  std::size_t keep = text.size();
  if (text.back() != '\n') {
    const std::size_t nl = text.rfind('\n');
    keep = nl == std::string::npos ? 0 : nl + 1;
  } else {
    // A whole last line that does not parse (a torn write with a newline) goes too.
    const std::size_t prev = text.rfind('\n', text.size() - 2);
    const std::size_t start = prev == std::string::npos ? 0 : prev + 1;
    if (!nlohmann::json::accept(text.substr(start, text.size() - 1 - start))) keep = start;
  }
  if (keep != text.size()) std::filesystem::resize_file(path, keep, ec);
}

}  // namespace tsswarm::coordinator
