#pragma once
// One camera frame, row-major, no padding, in one of two pixel formats:
//   rgb24: R, G, B bytes per pixel (files, tests);
//   yuyv:  YUV 4:2:2, Y0 U Y1 V per two pixels, BT.601 limited range (what
//          the e-puck's USB camera delivers; the V4L2 source passes it on
//          unconverted and the detector converts only the pixels it needs).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace tsswarm::runtime::camera {

enum class PixelFormat : std::uint8_t { rgb24, yuyv };

struct Frame {
  int width = 0;   // px (even for yuyv)
  int height = 0;  // px
  PixelFormat format = PixelFormat::rgb24;
  std::vector<std::uint8_t> data;  // width * height * bytes_per_pixel()

  int bytes_per_pixel() const { return format == PixelFormat::rgb24 ? 3 : 2; }
  void resize(int w, int h, PixelFormat f = PixelFormat::rgb24) {
    width = w;
    height = h;
    format = f;
    data.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(bytes_per_pixel()));
  }
  // rgb24 only: the pixel's R, G, B.
  const std::uint8_t* pixel(int col, int row) const {
    return data.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)) * 3u;
  }
  std::uint8_t* pixel(int col, int row) {
    return data.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(col)) * 3u;
  }
};

// The name of the first version (rgb24 only); kept for users of that name.
using RgbFrame = Frame;

// Converts a YUYV 4:2:2 image of width x height (width even) into an rgb24
// `out`. `yuyv` must hold width * height * 2 bytes. std::invalid_argument on
// a bad size.
void yuyv_to_rgb(std::span<const std::uint8_t> yuyv, int width, int height, Frame& out);
// `in` as rgb24 (a copy if it is rgb24 already).
Frame to_rgb(const Frame& in);
// One YUYV pixel (y, and the pair's u, v) -> R, G, B: the same arithmetic as
// yuyv_to_rgb.
void yuv_to_rgb(std::uint8_t y, std::uint8_t u, std::uint8_t v, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b);

// RGB -> YUV for one pixel (tests and synthetic YUYV frames).
void rgb_to_yuv(std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t& y, std::uint8_t& u, std::uint8_t& v);
// An rgb24 frame as yuyv (each pair's U and V are the mean of its two pixels').
Frame rgb_to_yuyv(const Frame& rgb);

}  // namespace tsswarm::runtime::camera
