// Whole-flight rendering: frames of the real model change as it flies, the MP4 reads back with
// the right codec, size, frame count and duration, and bad settings are refused clearly.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include "render/figures.h"
#include "render/frame_composer.h"
#include "render/video_renderer.h"
#include "sim/aircraft_loader.h"
#include "synthetic_flight.h"
#include "tests/support/mp4_probe.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

VideoSettings small() {
  VideoSettings s;
  s.width = 320;
  s.height = 180;
  s.fps = 10;
  s.progress = false;
  return s;
}

size_t differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(FrameComposer, FramesOfTheRealModelAreLitAndChange) {
  UniqueMjModel model = loadModel(kModel);
  const Plan plan = testing_flight::plan();
  const FlightLog log = testing_flight::log(plan);
  GlContext gl;
  const VideoSettings s = small();
  FrameComposer fc(gl, model.get(), plan, log, s);
  EXPECT_EQ(fc.frameCount(), 301);  // 30 s at 1x and 10 fps, both ends included
  std::vector<std::uint8_t> prev(320 * 180 * 3), cur(prev.size());
  for (int k : {100, 101, 102}) {
    fc.buildScene(k);
    fc.render();
    fc.readBottomUp(cur.data());
    size_t lit = 0;
    for (size_t i = 0; i + 2 < cur.size(); i += 3) lit += (cur[i] | cur[i + 1] | cur[i + 2]) > 24;
    // at least a tenth lit: the aircraft, scenery and charts (a model without a skybox has a black sky)
    EXPECT_GT(lit, cur.size() / 3 / 10) << "frame " << k << " is (nearly) blank";
    if (k > 100) {
      EXPECT_GT(differing(prev, cur), cur.size() / 500) << "frame " << k << " equals the previous one";
    }
    prev.swap(cur);
  }
}

TEST(RenderVideo, ShortClipReadsBack) {
  UniqueMjModel model = loadModel(kModel);
  const Plan plan = testing_flight::plan();
  const FlightLog log = testing_flight::log(plan);
  VideoSettings s = small();
  s.speed = 4;
  s.max_duration_s = 2;  // 2 s of video at 4x: the first 8 s of the flight
  const std::string path = ::testing::TempDir() + "flight.mp4";
  std::filesystem::remove(path);
  const VideoReport r = renderVideo(model.get(), plan, log, s, path);
  EXPECT_EQ(r.frames, 21);
  EXPECT_DOUBLE_EQ(r.speed, 4);
  const test::Mp4Probe p = test::probeMp4(path);
  EXPECT_EQ(p.codec, AV_CODEC_ID_H264);
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 180);
  EXPECT_EQ(p.packets, 21);
  EXPECT_NEAR(p.duration_s, 2.1, 1e-6);
}

TEST(RenderVideo, BadSettingsAreRefusedBeforeAnyOutput) {
  UniqueMjModel model = loadModel(kModel);
  const Plan plan = testing_flight::plan(5, 11);
  const FlightLog log = testing_flight::log(plan, 10);
  const std::string path = ::testing::TempDir() + "refused.mp4";
  std::filesystem::remove(path);
  auto message = [&](VideoSettings s) -> std::string {
    try {
      renderVideo(model.get(), plan, log, s, path);
    } catch (const RenderSettingsError& e) {
      return e.what();
    }
    return "";
  };
  VideoSettings w = small();
  w.width = 321;
  EXPECT_NE(message(w).find("render.width"), std::string::npos);
  VideoSettings c = small();
  c.camera = "drone";
  EXPECT_NE(message(c).find("render.camera: unknown camera 'drone' (expected side, chase or wide)"),
            std::string::npos);
  VideoSettings f = small();
  f.fps = 0;
  EXPECT_NE(message(f).find("render.fps"), std::string::npos);
  VideoSettings sp = small();
  sp.speed = -2;
  EXPECT_NE(message(sp).find("render.speed"), std::string::npos);
  VideoSettings pr = small();
  pr.preset = "quick";
  EXPECT_NE(message(pr).find("render.preset"), std::string::npos);
  VideoSettings q = small();
  q.crf = 99;
  EXPECT_NE(message(q).find("render.crf"), std::string::npos);
  EXPECT_THROW(renderVideo(model.get(), plan, FlightLog{}, small(), path), RenderSettingsError);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(PlaybackSpeed, AutoKeepsLongTransitionsWatchable) {
  VideoSettings s;  // auto, at most 60 s of video
  EXPECT_EQ(playbackSpeed(s, 30), 1);
  EXPECT_EQ(playbackSpeed(s, 61), 1.5);
  EXPECT_EQ(playbackSpeed(s, 470), 8);  // the energy-only run: 58.75 s of video
  EXPECT_EQ(playbackSpeed(s, 6000), 100);
  s.speed = 2.5;
  EXPECT_EQ(playbackSpeed(s, 470), 2.5);
}

TEST(CameraView, NamesParse) {
  EXPECT_EQ(parseCameraView("side"), CameraView::Side);
  EXPECT_EQ(parseCameraView("chase"), CameraView::Chase);
  EXPECT_EQ(parseCameraView("fixed"), CameraView::Wide);
  EXPECT_STREQ(cameraViewName(CameraView::Wide), "wide");
  EXPECT_THROW(parseCameraView("top"), std::invalid_argument);
}

TEST(CameraView, EveryViewRenders) {
  UniqueMjModel model = loadModel(kModel);
  const Plan plan = testing_flight::plan(10, 51);
  const FlightLog log = testing_flight::log(plan, 20);
  GlContext gl;
  for (const char* cam : {"side", "chase", "wide"}) {
    VideoSettings s = small();
    s.camera = cam;
    FrameComposer fc(gl, model.get(), plan, log, s);
    fc.buildScene(fc.frameCount() / 2);
    fc.render();
    std::vector<std::uint8_t> rgb(320 * 180 * 3);
    fc.readBottomUp(rgb.data());
    size_t lit = 0;
    for (size_t i = 0; i + 2 < rgb.size(); i += 3) lit += (rgb[i] | rgb[i + 1] | rgb[i + 2]) > 24;
    EXPECT_GT(lit, rgb.size() / 3 / 10) << cam;
  }
}

// reads a PNG back: its size, and how many distinct grey levels it has (a blank image has 1)
bool readPng(const std::string& path, int* w, int* h, size_t* colours) {
  png_image img;
  std::memset(&img, 0, sizeof(img));
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) return false;
  img.format = PNG_FORMAT_GRAY;
  std::vector<std::uint8_t> buf(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, buf.data(), 0, nullptr)) return false;
  *w = static_cast<int>(img.width);
  *h = static_cast<int>(img.height);
  bool seen[256] = {};
  for (auto v : buf) seen[v] = true;
  *colours = 0;
  for (bool b : seen) *colours += b;
  return true;
}

TEST(Figures, WritesThePaperFiguresAndSimVsPlan) {
  const Plan plan = testing_flight::plan();
  const FlightLog log = testing_flight::log(plan);
  const std::vector<IterationPoint> its = {{1, 1, 0.9, 2.5}, {1, 2, 0.6, 0.3}, {1, 3, 0.58, 1e-3}};
  const std::string dir = ::testing::TempDir() + "figures_test";
  std::filesystem::remove_all(dir);
  FigureSettings fs;
  fs.width = 800;
  fs.height = 500;
  const auto files = writeFigures(plan, its, log, dir, fs);
  ASSERT_EQ(files.size(), 5u);
  for (const std::string& f : files) {
    int w = 0, h = 0;
    size_t colours = 0;
    ASSERT_TRUE(readPng(f, &w, &h, &colours)) << f;
    EXPECT_EQ(w, 800);
    EXPECT_EQ(h, 500);
    EXPECT_GT(colours, 8u) << f << " looks blank";
  }
  // without a simulation there is no comparison figure
  EXPECT_EQ(writeFigures(plan, {}, FlightLog{}, dir + "/nosim", fs).size(), 4u);
}

}  // namespace
}  // namespace tiltwing
