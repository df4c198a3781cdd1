// Frame sources: binary PPM I/O, the file source (directory, list, single
// file, loop, errors), YUYV -> RGB, and the V4L2 source's errors on things
// that are not cameras.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "render.hpp"
#include "tsswarm/runtime/camera/blob_detector.hpp"
#include "tsswarm/runtime/camera/file_source.hpp"
#include "tsswarm/runtime/camera/v4l2_source.hpp"

namespace tsswarm::runtime::camera {
namespace {

Frame tiny(std::uint8_t tag) {
  Frame f;
  f.resize(4, 2);
  for (std::size_t i = 0; i < f.data.size(); ++i) f.data[i] = static_cast<std::uint8_t>(tag + i);
  return f;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream o(path, std::ios::binary);
  o << text;
}

TEST(CameraPpm, RoundTripsAndReadsCommentsInTheHeader) {
  testing::TempDir dir("ppm");
  const Frame f = tiny(7);
  write_ppm(dir.file("a.ppm"), f);
  Frame g;
  std::string err;
  ASSERT_TRUE(read_ppm(dir.file("a.ppm"), g, err)) << err;
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 2);
  EXPECT_EQ(g.data, f.data);
  std::string body(f.data.begin(), f.data.end());
  write_text(dir.file("c.ppm"), "P6\n# made by hand\n4 2 # size\n255\n" + body);
  ASSERT_TRUE(read_ppm(dir.file("c.ppm"), g, err)) << err;
  EXPECT_EQ(g.data, f.data);
}

TEST(CameraPpm, BadFilesGiveAnErrorNamingTheFile) {
  testing::TempDir dir("ppmbad");
  Frame g;
  std::string err;
  write_text(dir.file("p3.ppm"), "P3\n1 1\n255\n0 0 0\n");
  EXPECT_FALSE(read_ppm(dir.file("p3.ppm"), g, err));
  EXPECT_NE(err.find("p3.ppm: not a binary PPM"), std::string::npos) << err;
  write_text(dir.file("deep.ppm"), "P6\n1 1\n65535\n\0\0\0\0\0\0");
  EXPECT_FALSE(read_ppm(dir.file("deep.ppm"), g, err));
  EXPECT_NE(err.find("maxval 65535"), std::string::npos) << err;
  write_text(dir.file("short.ppm"), "P6\n4 2\n255\nabc");
  EXPECT_FALSE(read_ppm(dir.file("short.ppm"), g, err));
  EXPECT_NE(err.find("short.ppm: truncated PPM (3 of 24"), std::string::npos) << err;
  write_text(dir.file("hdr.ppm"), "P6\nfour 2\n255\n");
  EXPECT_FALSE(read_ppm(dir.file("hdr.ppm"), g, err));
  EXPECT_NE(err.find("malformed PPM header"), std::string::npos) << err;
  EXPECT_FALSE(read_ppm(dir.file("none.ppm"), g, err));
  EXPECT_NE(err.find("none.ppm: cannot open"), std::string::npos) << err;
}

TEST(FileFrameSource, ReadsADirectoryInNameOrderAndLoops) {
  testing::TempDir dir("dirsrc");
  write_ppm(dir.file("frame-002.ppm"), tiny(2));
  write_ppm(dir.file("frame-001.ppm"), tiny(1));
  write_text(dir.file("notes.txt"), "not a frame");
  FileFrameSource src(dir.path.string());
  std::string err;
  ASSERT_TRUE(src.open(err)) << err;
  ASSERT_EQ(src.files().size(), 2u);
  Frame f;
  for (std::uint8_t want : {1, 2, 1}) {
    ASSERT_TRUE(src.read(f, err)) << err;
    EXPECT_EQ(f.data[0], want);
  }
  EXPECT_EQ(src.frames_read(), 3u);
}

TEST(FileFrameSource, ReadsAListFileRelativeToItsFolderAndStopsWithoutLoop) {
  testing::TempDir dir("listsrc");
  std::filesystem::create_directories(dir.path / "sub");
  write_ppm(dir.file("sub/x.ppm"), tiny(5));
  write_ppm(dir.file("y.ppm"), tiny(9));
  write_text(dir.file("frames.txt"), "# replay\nsub/x.ppm\n\n" + dir.file("y.ppm") + "\n");
  FileFrameSource src(dir.file("frames.txt"), false);
  std::string err;
  ASSERT_TRUE(src.open(err)) << err;
  Frame f;
  ASSERT_TRUE(src.read(f, err)) << err;
  EXPECT_EQ(f.data[0], 5);
  ASSERT_TRUE(src.read(f, err)) << err;
  EXPECT_EQ(f.data[0], 9);
  EXPECT_FALSE(src.read(f, err));
  EXPECT_NE(err.find("end of frames"), std::string::npos) << err;
  // A single .ppm is a one-frame source.
  FileFrameSource one(dir.file("y.ppm"));
  ASSERT_TRUE(one.open(err)) << err;
  ASSERT_TRUE(one.read(f, err)) << err;
  EXPECT_EQ(f.data[0], 9);
}

TEST(FileFrameSource, OpenErrorsNameThePath) {
  testing::TempDir dir("srcerr");
  std::string err;
  FileFrameSource missing(dir.file("nothing"));
  EXPECT_FALSE(missing.open(err));
  EXPECT_NE(err.find(dir.file("nothing") + ": no such frame directory"), std::string::npos) << err;
  FileFrameSource empty(dir.path.string());
  EXPECT_FALSE(empty.open(err));
  EXPECT_NE(err.find("no .ppm frames"), std::string::npos) << err;
  write_text(dir.file("empty.txt"), "# nothing\n");
  FileFrameSource list(dir.file("empty.txt"));
  EXPECT_FALSE(list.open(err));
  EXPECT_NE(err.find("names no files"), std::string::npos) << err;
  Frame f;
  EXPECT_FALSE(list.read(f, err));
  EXPECT_NE(err.find("not open"), std::string::npos) << err;
}

TEST(CameraYuyv, ConvertsBackToTheLedColoursAndKeepsTheirClass) {
  for (const hal::Colour c : kDetectedColours) {
    const hal::Rgb8 v = hal::colour_rgb(c);
    std::uint8_t y = 0, u = 0, w = 0;
    rgb_to_yuv(v.r, v.g, v.b, y, u, w);
    const std::vector<std::uint8_t> pair = {y, u, y, w};
    Frame f;
    yuyv_to_rgb(pair, 2, 1, f);
    for (int k = 0; k < 2; ++k) {
      const std::uint8_t* p = f.pixel(k, 0);
      EXPECT_NEAR(p[0], v.r, 4) << hal::colour_name(c);
      EXPECT_NEAR(p[1], v.g, 4) << hal::colour_name(c);
      EXPECT_NEAR(p[2], v.b, 4) << hal::colour_name(c);
    }
  }
  Frame f;
  const std::vector<std::uint8_t> too_short(10, 0);
  EXPECT_THROW(yuyv_to_rgb(too_short, 4, 2, f), std::invalid_argument);
  EXPECT_THROW(yuyv_to_rgb(too_short, 3, 1, f), std::invalid_argument);
}

TEST(CameraYuyv, AYuyvFrameIsDetectedLikeItsRgbConversionAndTheScene) {
  const CameraCalibration cal = default_calibration();
  hal::RandomStream rng(3);
  Frame rgb = testing::floor_frame(cal, rng);
  const std::vector<hal::Blob> truth = {{hal::Colour::orange, 15.0, 0.5}, {hal::Colour::cyan, 22.0, -2.0},
                                        {hal::Colour::magenta, 10.0, 2.5}, {hal::Colour::red, 28.0, -0.7}};
  testing::render_blobs(rgb, cal, truth, rng, 2.5);
  const Frame yuyv = rgb_to_yuyv(rgb);
  ASSERT_EQ(yuyv.format, PixelFormat::yuyv);
  ASSERT_EQ(yuyv.data.size(), static_cast<std::size_t>(cal.width_px * cal.height_px * 2));
  Frame back;
  yuyv_to_rgb(yuyv.data, cal.width_px, cal.height_px, back);
  // Detecting on the YUYV frame (the robot's path) gives exactly what its
  // full RGB conversion gives.
  BlobDetector det(cal);
  std::vector<hal::Blob> direct, blobs;
  det.detect(yuyv, direct);
  det.detect(back, blobs);
  ASSERT_EQ(direct.size(), blobs.size());
  for (std::size_t i = 0; i < blobs.size(); ++i) {
    EXPECT_EQ(direct[i].colour, blobs[i].colour);
    EXPECT_EQ(direct[i].angle_rad, blobs[i].angle_rad);
    EXPECT_EQ(direct[i].distance_cm, blobs[i].distance_cm);
  }
  ASSERT_EQ(blobs.size(), truth.size());
  for (const hal::Blob& t : truth) {
    bool found = false;
    for (const hal::Blob& b : blobs)
      found = found || (b.colour == t.colour && std::abs(b.angle_rad - t.angle_rad) < 0.05 &&
                        std::abs(b.distance_cm - t.distance_cm) < 0.05 * t.distance_cm);
    EXPECT_TRUE(found) << hal::colour_name(t.colour);
  }
}

TEST(V4l2FrameSource, ErrorsNameTheDeviceAndTheCall) {
  std::string err;
  V4l2FrameSource missing("/dev/tsswarm-no-such-camera");
  EXPECT_FALSE(missing.open(err));
  EXPECT_NE(err.find("/dev/tsswarm-no-such-camera: cannot open the camera device"), std::string::npos) << err;
  EXPECT_FALSE(missing.is_open());
  V4l2FrameSource not_a_camera("/dev/null");
  EXPECT_FALSE(not_a_camera.open(err));
  EXPECT_NE(err.find("/dev/null: VIDIOC_QUERYCAP failed"), std::string::npos) << err;
  EXPECT_FALSE(not_a_camera.is_open());
  Frame f;
  EXPECT_FALSE(not_a_camera.read(f, err));
  EXPECT_NE(err.find("not open"), std::string::npos) << err;
  EXPECT_THROW(V4l2FrameSource("/dev/video0", V4l2Options{351, 288, 4, 50}), std::invalid_argument);
  EXPECT_THROW(V4l2FrameSource("/dev/video0", V4l2Options{352, 288, 1, 50}), std::invalid_argument);
}

}  // namespace
}  // namespace tsswarm::runtime::camera
