#pragma once
// BT.601 limited-range YUV -> RGB in 8.8 fixed point (the well-known integer
// coefficients 298, 409, 100, 208, 516) as per-byte tables and a clip table,
// shared by yuyv_to_rgb and the detector's YUYV path (internal header).
#include <cstdint>

namespace tsswarm::runtime::camera::detail {

struct YuvTables {
  int y[256], rv[256], gu[256], gv[256], bu[256];
  std::uint8_t clip_table[1024];  // index (x >> 8) + 384, x in 8.8
  const std::uint8_t* clip = clip_table + 384;
  YuvTables() {
    for (int i = 0; i < 256; ++i) {
      y[i] = 298 * (i - 16) + 128;
      rv[i] = 409 * (i - 128);
      gu[i] = -100 * (i - 128);
      gv[i] = -208 * (i - 128);
      bu[i] = 516 * (i - 128);
    }
    for (int i = 0; i < 1024; ++i) clip_table[i] = static_cast<std::uint8_t>(i < 384 ? 0 : (i > 384 + 255 ? 255 : i - 384));
  }
  YuvTables(const YuvTables&) = delete;
  YuvTables& operator=(const YuvTables&) = delete;
};

inline const YuvTables& yuv_tables() {
  static const YuvTables t;
  return t;
}

inline void yuv_pixel(const YuvTables& t, std::uint8_t y, std::uint8_t u, std::uint8_t v, std::uint8_t& r,
                      std::uint8_t& g, std::uint8_t& b) {
  const int yy = t.y[y];
  r = t.clip[(yy + t.rv[v]) >> 8];
  g = t.clip[(yy + t.gu[u] + t.gv[v]) >> 8];
  b = t.clip[(yy + t.bu[u]) >> 8];
}

}  // namespace tsswarm::runtime::camera::detail
