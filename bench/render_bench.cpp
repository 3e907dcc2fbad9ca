// Render throughput at 1280x720 with 4x MSAA: the end-to-end video pipeline (scene, overlay,
// strip charts, readback, RGB->YUV, x264, mp4) beside bare mjr_render + mjr_readPixels of the
// same scene, plus the stages in between so a miss can be located.
//   render_bench [MODEL.xml [plan.csv sim.csv]] [--benchmark_* flags]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "planner/plan_csv.h"
#include "render/async_encoder.h"
#include "render/frame_composer.h"
#include "render/video_encoder.h"
#include "sim/aircraft_loader.h"
#include "../tests/render/synthetic_flight.h"

namespace tiltwing {
namespace {

struct Setup {
  UniqueMjModel model;
  Plan plan;
  FlightLog log;
  VideoSettings settings;  // the defaults: 1280x720, 30 fps, 4x MSAA, crf 23, veryfast, side camera
};
Setup* g = nullptr;

std::string tmpMp4() { return "/tmp/tiltwing_render_bench_" + std::to_string(::getpid()) + ".mp4"; }

// bare: the same scene (aircraft and scenery) rebuilt once, then only mjr_render + mjr_readPixels
void BM_BareRenderRead(benchmark::State& state) {
  GlContext gl;
  FrameComposer fc(gl, g->model.get(), g->plan, g->log, g->settings);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(g->settings.width) * g->settings.height * 3);
  fc.buildScene(fc.frameCount() / 3);
  for (auto _ : state) {
    fc.renderer().render(fc.sceneViewport());
    fc.renderer().readPixelsBottomUp(rgb.data());
    benchmark::DoNotOptimize(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// per-frame scene building: pose, mj_forward, mjv_updateScene, propellers, scenery geoms
void BM_BuildScene(benchmark::State& state) {
  GlContext gl;
  FrameComposer fc(gl, g->model.get(), g->plan, g->log, g->settings);
  int k = 0;
  for (auto _ : state) fc.buildScene(k++ % fc.frameCount());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// everything of a frame except encoding: scene, render, overlay, charts, readback
void BM_ComposeFrame(benchmark::State& state) {
  GlContext gl;
  FrameComposer fc(gl, g->model.get(), g->plan, g->log, g->settings);
  std::vector<std::uint8_t> rgb(static_cast<size_t>(g->settings.width) * g->settings.height * 3);
  int k = 0;
  for (auto _ : state) {
    fc.buildScene(k++ % fc.frameCount());
    fc.render();
    fc.readBottomUp(rgb.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// encoding alone (sws_scale + x264 + mp4) of rendered frames
void BM_EncodeOnly(benchmark::State& state) {
  const VideoSettings& s = g->settings;
  std::vector<std::vector<std::uint8_t>> frames;
  {
    GlContext gl;
    FrameComposer fc(gl, g->model.get(), g->plan, g->log, s);
    for (int i = 0; i < 30; ++i) {
      frames.emplace_back(static_cast<size_t>(s.width) * s.height * 3);
      fc.buildScene(i * 10);
      fc.render();
      fc.readBottomUp(frames.back().data());
    }
  }
  VideoEncoderSettings es;
  es.width = s.width, es.height = s.height, es.fps = s.fps, es.crf = s.crf, es.preset = s.preset;
  auto enc = std::make_unique<VideoEncoder>(tmpMp4(), es);
  size_t i = 0;
  for (auto _ : state) enc->addFrame(frames[i++ % frames.size()].data(), true);
  enc->finish();
  std::remove(tmpMp4().c_str());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// end to end, as renderVideo() runs it: compose each frame, encode on a second thread (arg 1) or inline (arg 0)
void BM_Pipeline(benchmark::State& state) {
  const bool threaded = state.range(0) != 0;
  const VideoSettings& s = g->settings;
  GlContext gl;
  FrameComposer fc(gl, g->model.get(), g->plan, g->log, s);
  VideoEncoderSettings es;
  es.width = s.width, es.height = s.height, es.fps = s.fps, es.crf = s.crf, es.preset = s.preset;
  std::unique_ptr<AsyncVideoEncoder> async;
  std::unique_ptr<VideoEncoder> sync;
  std::vector<std::uint8_t> rgb(static_cast<size_t>(s.width) * s.height * 3);
  if (threaded) {
    async = std::make_unique<AsyncVideoEncoder>(tmpMp4(), es);
  } else {
    sync = std::make_unique<VideoEncoder>(tmpMp4(), es);
  }
  int k = 0;
  for (auto _ : state) {
    fc.buildScene(k++ % fc.frameCount());
    fc.render();
    if (threaded) {
      fc.readBottomUp(async->acquire());
      async->submit();
    } else {
      fc.readBottomUp(rgb.data());
      sync->addFrame(rgb.data(), true);
    }
  }
  // the frames still queued belong to the measurement
  if (threaded) async->finish(); else sync->finish();
  std::remove(tmpMp4().c_str());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// keeps each benchmark's fps for the closing comparison
class Reporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> fps;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      auto it = r.counters.find("fps");
      if (it != r.counters.end()) fps[r.benchmark_name()] = it->second;
    }
  }
};

}  // namespace
}  // namespace tiltwing

int main(int argc, char** argv) {
  using namespace tiltwing;
  benchmark::Initialize(&argc, argv);
  Setup setup;
  const std::string model = argc > 1 ? argv[1] : std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";
  setup.model = loadModel(model);
  if (argc > 3) {
    setup.plan = readPlanCsv(argv[2]);
    setup.log = readFlightLogCsv(argv[3]);
  } else {
    setup.plan = testing_flight::plan();
    setup.log = testing_flight::log(setup.plan);
  }
  setup.settings.progress = false;
  g = &setup;
  const double min_time = 3.0;  // seconds per benchmark: enough frames for a steady rate
  benchmark::RegisterBenchmark("BareRenderRead", BM_BareRenderRead)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("BuildScene", BM_BuildScene)->MinTime(1.0)->UseRealTime();
  benchmark::RegisterBenchmark("ComposeFrame", BM_ComposeFrame)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("EncodeOnly", BM_EncodeOnly)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("Pipeline", BM_Pipeline)->Arg(0)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("Pipeline", BM_Pipeline)->Arg(1)->MinTime(min_time)->UseRealTime();
  Reporter rep;
  {
    GlContext gl;
    std::printf("model %s; GL_RENDERER %s; %u hardware threads\n", model.c_str(), gl.renderer().c_str(),
                std::thread::hardware_concurrency());
  }
  const VideoSettings& s = setup.settings;
  std::printf("settings: %dx%d, %d fps, MSAA %dx, shadows off, reflections off, camera %s, x264 preset %s crf %d,"
              " strip charts %s, overlay %s\n", s.width, s.height, s.fps, s.samples, s.camera.c_str(),
              s.preset.c_str(), s.crf, s.strip_charts ? "on" : "off", s.overlay ? "on" : "off");
  benchmark::RunSpecifiedBenchmarks(&rep);
  const double bare = rep.fps["BareRenderRead/min_time:3.000/real_time"];
  double best = 0;
  std::string best_name;
  for (const auto& [name, f] : rep.fps) {
    if (name.rfind("Pipeline", 0) == 0 && f > best) best = f, best_name = name;
  }
  if (bare > 0 && best > 0) {
    std::printf("\nbare mjr_render+mjr_readPixels: %.1f fps\n", bare);
    std::printf("end-to-end render+encode (%s): %.1f fps = %.0f%% of bare (target >= 85%% and >= 30 fps: %s)\n",
                best_name.c_str(), best, 100 * best / bare, best >= 0.85 * bare && best >= 30 ? "met" : "MISSED");
  }
  benchmark::Shutdown();
  return 0;
}
