// Cost of blob detection on one 352 x 288 frame (docs/performance.md):
//   BM_Detect: rgb24 frame -> blobs;
//   BM_DetectYuyv: yuyv frame -> blobs, what the robot's sense phase does per
//     step (the V4L2 source passes YUYV on; only mask pixels are converted);
//   BM_YuyvToRgb: a full-frame YUYV -> RGB conversion, for comparison.
// The frame: dark noisy floor, 9 robots x 3 LEDs and 3 TAM LEDs as 13-pixel
// discs inside the mirror circle, built with the default calibration.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/calibration.hpp"
#include "tsswarm/runtime/camera/frame.hpp"

namespace {

using namespace tsswarm::runtime::camera;
using tsswarm::hal::Colour;

Frame scene(const CameraCalibration& cal) {
  Frame f;
  f.resize(cal.width_px, cal.height_px);
  std::uint32_t s = 12345;
  for (auto& b : f.data) {
    s = s * 1664525u + 1013904223u;
    b = static_cast<std::uint8_t>(40 + (s >> 27));  // grey floor 40..71
  }
  const Colour cols[] = {Colour::cyan, Colour::yellow, Colour::magenta, Colour::red, Colour::green, Colour::blue,
                         Colour::orange};
  int k = 0;
  for (int i = 0; i < 30; ++i) {
    const double a = i * 2.0 * std::numbers::pi / 30.0;
    const double r = 45.0 + 4.0 * (i % 10);
    const double cx = cal.centre_x_px + r * std::cos(a), cy = cal.centre_y_px - r * std::sin(a);
    const auto rgb = tsswarm::hal::colour_rgb(cols[k++ % 7]);
    for (int row = static_cast<int>(cy) - 3; row <= static_cast<int>(cy) + 3; ++row)
      for (int col = static_cast<int>(cx) - 3; col <= static_cast<int>(cx) + 3; ++col)
        if ((col - cx) * (col - cx) + (row - cy) * (row - cy) <= 4.0) {
          std::uint8_t* p = f.pixel(col, row);
          p[0] = rgb.r;
          p[1] = rgb.g;
          p[2] = rgb.b;
        }
  }
  return f;
}

void BM_Detect(benchmark::State& state) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  const Frame f = scene(cal);
  std::vector<tsswarm::hal::Blob> blobs;
  for (auto _ : state) {
    det.detect(f, blobs);
    benchmark::DoNotOptimize(blobs.data());
  }
  state.counters["blobs"] = static_cast<double>(blobs.size());
}
BENCHMARK(BM_Detect);

void BM_YuyvToRgb(benchmark::State& state) {
  const CameraCalibration cal = default_calibration();
  const Frame yuyv = rgb_to_yuyv(scene(cal));
  Frame out;
  for (auto _ : state) {
    yuyv_to_rgb(yuyv.data, cal.width_px, cal.height_px, out);
    benchmark::DoNotOptimize(out.data.data());
  }
}
BENCHMARK(BM_YuyvToRgb);

void BM_DetectYuyv(benchmark::State& state) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  const Frame yuyv = rgb_to_yuyv(scene(cal));
  std::vector<tsswarm::hal::Blob> blobs;
  for (auto _ : state) {
    det.detect(yuyv, blobs);
    benchmark::DoNotOptimize(blobs.data());
  }
  state.counters["blobs"] = static_cast<double>(blobs.size());
}
BENCHMARK(BM_DetectYuyv);

}  // namespace

// `bench_lb_camera --frames N` skips Google Benchmark and runs N detections
// on the YUYV frame (what the robot does per step; `--frames N rgb`: on the
// rgb24 frame), for callgrind:
//   valgrind --tool=callgrind --toggle-collect='*BlobDetector::detect*' bench_lb_camera --frames 10
int main(int argc, char** argv) {
  if ((argc == 3 || argc == 4) && std::string(argv[1]) == "--frames") {
    const int n = std::stoi(argv[2]);
    const CameraCalibration cal = default_calibration();
    BlobDetector det(cal);
    const Frame rgb = scene(cal);
    const Frame frame = argc == 4 && std::string(argv[3]) == "rgb" ? rgb : rgb_to_yuyv(rgb);
    std::vector<tsswarm::hal::Blob> blobs;
    for (int i = 0; i < n; ++i) det.detect(frame, blobs);
    std::printf("%d frames, %zu blobs per frame\n", n, blobs.size());
    return blobs.size() == 30 ? 0 : 1;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
