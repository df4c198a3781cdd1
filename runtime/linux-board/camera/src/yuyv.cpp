// YUYV 4:2:2 <-> RGB, BT.601 limited range, integer arithmetic (the
// well-known 8-bit fixed-point coefficients).
#include <stdexcept>

#include "tsswarm/runtime/camera/frame.hpp"
#include "yuv_tables.hpp"

namespace tsswarm::runtime::camera {
namespace {

inline std::uint8_t clip(int v) { return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

}  // namespace

void yuyv_to_rgb(std::span<const std::uint8_t> yuyv, int width, int height, Frame& out) {
  if (width <= 0 || height <= 0 || width % 2 != 0)
    throw std::invalid_argument("yuyv_to_rgb: width must be even and positive, height positive");
  const std::size_t pairs = static_cast<std::size_t>(width / 2) * static_cast<std::size_t>(height);
  if (yuyv.size() < pairs * 4u) throw std::invalid_argument("yuyv_to_rgb: buffer smaller than width * height * 2");
  out.resize(width, height);
  const detail::YuvTables& t = detail::yuv_tables();
  const std::uint8_t* cl = t.clip;
  const std::uint8_t* s = yuyv.data();
  std::uint8_t* p = out.data.data();
  for (std::size_t i = 0; i < pairs; ++i, s += 4, p += 6) {
    const int y0 = t.y[s[0]], y1 = t.y[s[2]];
    const int rv = t.rv[s[3]], g = t.gu[s[1]] + t.gv[s[3]], bu = t.bu[s[1]];
    p[0] = cl[(y0 + rv) >> 8];
    p[1] = cl[(y0 + g) >> 8];
    p[2] = cl[(y0 + bu) >> 8];
    p[3] = cl[(y1 + rv) >> 8];
    p[4] = cl[(y1 + g) >> 8];
    p[5] = cl[(y1 + bu) >> 8];
  }
}

Frame to_rgb(const Frame& in) {
  if (in.format == PixelFormat::rgb24) return in;
  Frame out;
  yuyv_to_rgb(in.data, in.width, in.height, out);
  return out;
}

void yuv_to_rgb(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
  detail::yuv_pixel(detail::yuv_tables(), y, u, v, r, g, b);
}

Frame rgb_to_yuyv(const Frame& rgb) {
  if (rgb.format != PixelFormat::rgb24 || rgb.width % 2 != 0)
    throw std::invalid_argument("rgb_to_yuyv: needs an rgb24 frame of even width");
  Frame out;
  out.resize(rgb.width, rgb.height, PixelFormat::yuyv);
  for (int row = 0; row < rgb.height; ++row)
    for (int col = 0; col < rgb.width; col += 2) {
      std::uint8_t y0, u0, v0, y1, u1, v1;
      const std::uint8_t* a = rgb.pixel(col, row);
      const std::uint8_t* b = rgb.pixel(col + 1, row);
      rgb_to_yuv(a[0], a[1], a[2], y0, u0, v0);
      rgb_to_yuv(b[0], b[1], b[2], y1, u1, v1);
      std::uint8_t* q = out.data.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(rgb.width) +
                                           static_cast<std::size_t>(col)) * 2u;
      q[0] = y0;
      q[1] = static_cast<std::uint8_t>((u0 + u1 + 1) / 2);
      q[2] = y1;
      q[3] = static_cast<std::uint8_t>((v0 + v1 + 1) / 2);
    }
  return out;
}

void rgb_to_yuv(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t& y, std::uint8_t& u, std::uint8_t& v) {
  y = clip(((66 * r + 129 * g + 25 * b + 128) >> 8) + 16);
  u = clip(((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128);
  v = clip(((112 * r - 94 * g - 18 * b + 128) >> 8) + 128);
}

}  // namespace tsswarm::runtime::camera
