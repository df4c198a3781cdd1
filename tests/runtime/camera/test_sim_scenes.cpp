// The detector against sim-hal's camera model. A scene is a sim-hal world
// state (arena with TAMs, a viewing robot, neighbours whose RGB LEDs show
// cyan / yellow / magenta, TAMs lit in task colours); sim::sense_camera gives
// the blobs the simulated camera sees; the test renders those blobs into a
// 352 x 288 frame with the calibration's pixel-radius model (render.hpp,
// LED discs of radius 2.2 px, per-channel noise, a noisy floor) and runs the
// real detector on it. Each sim blob must be matched one-to-one by a detected
// blob of the same colour, on the RGB frame and on its YUYV version (what the
// V4L2 source hands the detector), within
//     angle:    kAngleTolRad = 0.02 rad (about 1.1 degrees)
//     distance: kDistTolFrac = 2 % of the true distance + 0.2 cm
// and no other blob may be detected. Scenes are drawn at random from a seed
// and kept only if every two rendered LEDs are at least 7 px apart (the
// detector, like the real camera, merges LEDs that touch in the image) and no
// LED is within 1 cm of the 33.5 cm range (sim and detector cut there).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/sim/arena.hpp"
#include "tsswarm/sim/sensor_models.hpp"
#include "tsswarm/sim/spatial_grid.hpp"

namespace tsswarm::runtime::camera {
namespace {

constexpr double kAngleTolRad = 0.02;
constexpr double kDistTolFrac = 0.02;
constexpr double kDistTolCm = 0.2;

using sim::Vec2;

struct SimScene {
  SimScene() : arena(cfg.arena, cfg.tam) { tams.resize(arena.tams().size()); }

  int add(Vec2 p, double heading, hal::Colour led) {
    pos.push_back(p);
    heading_rad.push_back(heading);
    act.emplace_back();
    act.back().rgb = led;
    return static_cast<int>(pos.size()) - 1;
  }

  // The simulated camera of robot `viewer`.
  std::vector<hal::Blob> sense(int viewer) {
    const double r = arena.circumradius_m();
    grid.configure({-r, -r}, {r, r}, 0.1);
    grid.build(pos);
    facing.clear();
    for (double h : heading_rad) facing.push_back(sim::unit(h));
    const sim::SenseContext ctx{cfg, arena, grid, pos, heading_rad, facing, act, tams, 1.0};
    hal::RandomStream noise(1);
    std::vector<hal::Blob> out;
    sim::sense_camera(ctx, viewer, noise, out);
    return out;
  }

  sim::WorldConfig cfg;  // default: hexagon of side 0.9 m with 3 TAMs, camera range 0.335 m
  sim::Arena arena;
  sim::SpatialGrid grid;
  std::vector<Vec2> pos;
  std::vector<double> heading_rad;
  std::vector<Vec2> facing;
  std::vector<sim::RobotActuation> act;
  std::vector<sim::TamView> tams;
};

double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2 * testing::kPi);
  if (d > testing::kPi) d -= 2 * testing::kPi;
  if (d < -testing::kPi) d += 2 * testing::kPi;
  return std::abs(d);
}

bool renderable(const CameraCalibration& cal, const std::vector<hal::Blob>& blobs) {
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    if (blobs[i].distance_cm > cal.max_distance_cm - 1.0) return false;
    const auto a = testing::blob_pixel(cal, blobs[i].distance_cm, blobs[i].angle_rad);
    for (std::size_t j = i + 1; j < blobs.size(); ++j) {
      const auto b = testing::blob_pixel(cal, blobs[j].distance_cm, blobs[j].angle_rad);
      if (std::hypot(a.col - b.col, a.row - b.row) < 7.0) return false;
    }
  }
  return true;
}

struct MatchStats {
  double worst_angle = 0, worst_dist_frac = 0;
  int blobs = 0;
};

// One-to-one match of `truth` by `got` (greedy on the nearest in angle).
void expect_match(const std::vector<hal::Blob>& truth, const std::vector<hal::Blob>& got, MatchStats& st,
                  const std::string& what) {
  ASSERT_EQ(got.size(), truth.size()) << what;
  std::vector<bool> used(got.size(), false);
  for (const hal::Blob& t : truth) {
    int best = -1;
    for (std::size_t k = 0; k < got.size(); ++k) {
      if (used[k] || got[k].colour != t.colour) continue;
      if (best < 0 || angle_diff(got[k].angle_rad, t.angle_rad) <
                          angle_diff(got[static_cast<std::size_t>(best)].angle_rad, t.angle_rad))
        best = static_cast<int>(k);
    }
    ASSERT_GE(best, 0) << what << ": no " << hal::colour_name(t.colour) << " blob for the one at " << t.angle_rad
                       << " rad, " << t.distance_cm << " cm";
    used[static_cast<std::size_t>(best)] = true;
    const hal::Blob& g = got[static_cast<std::size_t>(best)];
    const double da = angle_diff(g.angle_rad, t.angle_rad);
    const double dd = std::abs(g.distance_cm - t.distance_cm);
    EXPECT_LE(da, kAngleTolRad) << what << " " << hal::colour_name(t.colour) << " at " << t.distance_cm << " cm";
    EXPECT_LE(dd, kDistTolFrac * t.distance_cm + kDistTolCm)
        << what << " " << hal::colour_name(t.colour) << " at " << t.distance_cm << " cm";
    st.worst_angle = std::max(st.worst_angle, da);
    st.worst_dist_frac = std::max(st.worst_dist_frac, dd / t.distance_cm);
    ++st.blobs;
  }
}

TEST(CameraOnSimScenes, AFixedSceneNextToATam) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  SimScene s;
  const sim::TamBody& tam = s.arena.tams()[0];
  s.tams[0].colour = hal::Colour::orange;
  // The viewer 20 cm in front of TAM 0, facing it.
  const Vec2 v = tam.led + tam.inward * 0.20;
  const double facing_tam = std::atan2(-tam.inward.y, -tam.inward.x);
  s.add(v, facing_tam, hal::Colour::cyan);
  // Neighbours: one on the left, one behind, one on the right.
  const Vec2 left{-tam.inward.y, tam.inward.x};
  s.add(v + left * 0.12, 0.3, hal::Colour::yellow);
  s.add(v + tam.inward * 0.15, 2.6, hal::Colour::magenta);
  const int far = s.add(v - left * 0.22, 0.0, hal::Colour::cyan);
  // Its heading: the first (in 0.25 rad steps) whose LEDs do not touch in the image.
  std::vector<hal::Blob> truth;
  for (double h = 0.0; h < 2 * testing::kPi; h += 0.25) {
    s.heading_rad[static_cast<std::size_t>(far)] = h;
    truth = s.sense(0);
    if (renderable(cal, truth)) break;
  }
  ASSERT_EQ(truth.size(), 10u);  // 3 robots x 3 LEDs + the TAM
  ASSERT_TRUE(renderable(cal, truth));
  hal::RandomStream rng(5);
  Frame f = testing::floor_frame(cal, rng);
  testing::render_blobs(f, cal, truth, rng);
  std::vector<hal::Blob> got;
  det.detect(f, got);
  MatchStats st;
  expect_match(truth, got, st, "fixed scene");
  // The TAM is straight ahead, 20 cm away.
  const auto tam_blob = std::find_if(got.begin(), got.end(), [](const hal::Blob& b) { return b.colour == hal::Colour::orange; });
  ASSERT_NE(tam_blob, got.end());
  EXPECT_NEAR(tam_blob->angle_rad, 0.0, kAngleTolRad);
  EXPECT_NEAR(tam_blob->distance_cm, 20.0, 0.02 * 20.0 + kDistTolCm);
}

TEST(CameraOnSimScenes, RandomScenesMatchWithinTolerance) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  hal::RandomStream rng(2026);
  const hal::Colour roles[] = {hal::Colour::cyan, hal::Colour::yellow, hal::Colour::magenta, hal::Colour::off};
  const hal::Colour tasks[] = {hal::Colour::red, hal::Colour::green, hal::Colour::blue, hal::Colour::orange};
  MatchStats st, st_yuyv;
  int scenes = 0, attempts = 0;
  while (scenes < 40 && attempts < 5000) {
    ++attempts;
    SimScene s;
    // Viewer: near a random TAM (so the TAM is in range) or anywhere central.
    const int k = static_cast<int>(rng.below(3));
    const sim::TamBody& tam = s.arena.tams()[static_cast<std::size_t>(k)];
    for (std::size_t t = 0; t < s.tams.size(); ++t) s.tams[t].colour = tasks[rng.below(4)];
    const Vec2 v = tam.led + tam.inward * rng.uniform(0.12, 0.3) +
                   Vec2{-tam.inward.y, tam.inward.x} * rng.uniform(-0.1, 0.1);
    s.add(v, rng.uniform(-testing::kPi, testing::kPi), hal::Colour::cyan);
    const int n = 2 + static_cast<int>(rng.below(4));
    int placed = 0;
    for (int tries = 0; placed < n && tries < 200; ++tries) {
      const double d = rng.uniform(0.075, 0.30), a = rng.uniform(-testing::kPi, testing::kPi);
      const Vec2 p = v + Vec2{std::cos(a), std::sin(a)} * d;
      bool ok = s.arena.tams().size() > 0;
      for (const Vec2 q : s.pos) ok = ok && sim::norm(p - q) >= 2 * sim::kRobotRadiusM + 0.002;
      for (const sim::TamBody& b : s.arena.tams()) ok = ok && !b.touches(p);
      if (!ok) continue;
      s.add(p, rng.uniform(-testing::kPi, testing::kPi), roles[rng.below(4)]);
      ++placed;
    }
    const std::vector<hal::Blob> truth = s.sense(0);
    if (truth.size() < 3 || !renderable(cal, truth)) continue;
    Frame f = testing::floor_frame(cal, rng);
    testing::render_blobs(f, cal, truth, rng);
    std::vector<hal::Blob> got;
    det.detect(f, got);
    expect_match(truth, got, st, "scene " + std::to_string(scenes));
    // The robot's path: the camera's YUYV (chroma shared by pixel pairs).
    det.detect(rgb_to_yuyv(f), got);
    expect_match(truth, got, st_yuyv, "scene " + std::to_string(scenes) + " as YUYV");
    ++scenes;
  }
  EXPECT_EQ(scenes, 40) << "could not draw enough renderable scenes in " << attempts << " attempts";
  EXPECT_GE(st.blobs, 200);
  std::printf("[ scenes ] %d scenes, %d blobs; worst angle error %.4f rad (YUYV %.4f), worst distance error %.2f %% "
              "(YUYV %.2f %%)\n",
              scenes, st.blobs, st.worst_angle, st_yuyv.worst_angle, 100.0 * st.worst_dist_frac,
              100.0 * st_yuyv.worst_dist_frac);
}

TEST(CameraOnSimScenes, TheViewersOwnLedsAndLedsOutOfRangeAreNotSeen) {
  const CameraCalibration cal = default_calibration();
  BlobDetector det(cal);
  SimScene s;
  const Vec2 c{0.0, 0.0};
  s.add(c, 0.0, hal::Colour::magenta);                        // the viewer's own LEDs: not in the sim's list
  s.add(c + Vec2{0.40, 0.0}, 0.0, hal::Colour::yellow);      // beyond 0.335 m
  s.add(c + Vec2{0.0, 0.18}, 0.0, hal::Colour::yellow);      // seen, on the left (+pi/2)
  const std::vector<hal::Blob> truth = s.sense(0);
  ASSERT_EQ(truth.size(), 3u);
  hal::RandomStream rng(9);
  Frame f = testing::floor_frame(cal, rng);
  testing::render_blobs(f, cal, truth, rng);
  // Draw the far robot's LEDs where the model would put them (40 cm): the
  // detector must cut them at max_distance_cm, as the sim does at its range.
  const std::vector<hal::Blob> far = {{hal::Colour::yellow, 38.0, -0.05}, {hal::Colour::yellow, 42.0, 0.05}};
  testing::render_blobs(f, cal, far, rng);
  std::vector<hal::Blob> got;
  det.detect(f, got);
  MatchStats st;
  expect_match(truth, got, st, "range scene");
  for (const hal::Blob& b : got) EXPECT_NEAR(b.angle_rad, testing::kPi / 2, 0.15);
}

}  // namespace
}  // namespace tsswarm::runtime::camera
