// Frames from binary PPM files (file_source.hpp).
#include "tsswarm/runtime/camera/file_source.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace tsswarm::runtime::camera {
namespace fs = std::filesystem;
namespace {

bool ends_with_ppm(const std::string& s) { return s.size() >= 4 && s.compare(s.size() - 4, 4, ".ppm") == 0; }

// Next header token of a PPM, skipping whitespace and '#' comments.
bool token(std::istream& in, std::string& out) {
  out.clear();
  int ch = in.get();
  while (ch != EOF) {
    if (ch == '#') {
      while (ch != EOF && ch != '\n') ch = in.get();
    } else if (std::isspace(ch) == 0) {
      break;
    }
    ch = in.get();
  }
  while (ch != EOF && std::isspace(ch) == 0 && ch != '#') {
    out.push_back(static_cast<char>(ch));
    ch = in.get();
  }
  return !out.empty();  // the single whitespace after maxval is consumed here
}

bool to_int(const std::string& s, int& v) {
  if (s.empty() || s.size() > 6 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  v = std::stoi(s);
  return true;
}

}  // namespace

bool read_ppm(const std::string& path, Frame& out, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the image file";
    return false;
  }
  std::string magic, w, h, maxval;
  if (!token(in, magic) || magic != "P6") {
    error = path + ": not a binary PPM (expected magic \"P6\")";
    return false;
  }
  int width = 0, height = 0, mv = 0;
  if (!token(in, w) || !token(in, h) || !token(in, maxval) || !to_int(w, width) || !to_int(h, height) ||
      !to_int(maxval, mv) || width <= 0 || height <= 0 || width > 8192 || height > 8192) {
    error = path + ": malformed PPM header (width, height, maxval)";
    return false;
  }
  if (mv != 255) {
    error = path + ": PPM maxval " + std::to_string(mv) + " is not supported (only 255, 8-bit)";
    return false;
  }
  out.resize(width, height);
  in.read(reinterpret_cast<char*>(out.data.data()), static_cast<std::streamsize>(out.data.size()));
  if (in.gcount() != static_cast<std::streamsize>(out.data.size())) {
    error = path + ": truncated PPM (" + std::to_string(in.gcount()) + " of " + std::to_string(out.data.size()) +
            " pixel bytes)";
    return false;
  }
  return true;
}

void write_ppm(const std::string& path, const Frame& frame) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << "P6\n" << frame.width << ' ' << frame.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(frame.data.data()), static_cast<std::streamsize>(frame.data.size()));
  out.close();
  if (!out) throw std::runtime_error(path + ": write failed");
}

FileFrameSource::FileFrameSource(std::string path, bool loop) : path_(std::move(path)), loop_(loop) {}

bool FileFrameSource::open(std::string& error) {
  open_ = false;
  files_.clear();
  next_ = 0;
  std::error_code ec;
  const fs::path p(path_);
  if (fs::is_directory(p, ec)) {
    for (fs::directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->is_regular_file(ec) && ends_with_ppm(it->path().filename().string())) files_.push_back(it->path().string());
    }
    if (ec) {
      error = path_ + ": cannot list the frame directory: " + ec.message();
      return false;
    }
    std::sort(files_.begin(), files_.end());
    if (files_.empty()) {
      error = path_ + ": no .ppm frames in the directory";
      return false;
    }
  } else if (fs::is_regular_file(p, ec)) {
    if (ends_with_ppm(path_)) {
      files_.push_back(path_);
    } else {
      std::ifstream list(path_);
      if (!list) {
        error = path_ + ": cannot open the frame list";
        return false;
      }
      std::string line;
      while (std::getline(list, line)) {
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())) != 0) line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        const fs::path f(line);
        files_.push_back(f.is_absolute() ? f.string() : (p.parent_path() / f).string());
      }
      if (files_.empty()) {
        error = path_ + ": the frame list names no files";
        return false;
      }
    }
  } else {
    error = path_ + ": no such frame directory, list or .ppm file";
    return false;
  }
  open_ = true;
  return true;
}

bool FileFrameSource::read(Frame& out, std::string& error) {
  if (!open_) {
    error = path_ + ": frame source is not open";
    return false;
  }
  if (next_ >= files_.size()) {
    if (!loop_) {
      error = path_ + ": end of frames (" + std::to_string(files_.size()) + " files, loop off)";
      return false;
    }
    next_ = 0;
  }
  if (!read_ppm(files_[next_], out, error)) return false;
  ++next_;
  ++frames_read_;
  return true;
}

}  // namespace tsswarm::runtime::camera
