// Render throughput at 1280x720 with 4x MSAA: the end-to-end video pipeline (scene, overlay,
// strip charts, readback, RGB->YUV, x264, mp4) beside bare mjr_render + mjr_readPixels of the
// same scene, plus the stages in between so a miss can be located. BareVsPipeline also measures
// the default anti-aliasing, FXAA without multisampling (render/fxaa.h), in the same rounds.
//   render_bench [MODEL.xml [plan.csv sim.csv]] [--benchmark_* flags]
//   env TILTWING_BENCH_SAMPLES=0|2|4, TILTWING_BENCH_PRESET=ultrafast|veryfast|... override the defaults
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include "planner/plan_csv.h"
#include "render/async_encoder.h"
#include "render/frame_composer.h"
#include "render/fxaa.h"
#include "render/video_encoder.h"
#include "render/video_renderer.h"
#include "sim/aircraft_loader.h"
#include "../tests/render/synthetic_flight.h"

namespace tiltwing {
namespace {

struct Setup {
  UniqueMjModel model;
  Plan plan;
  FlightLog log;
  VideoSettings settings;  // 1280x720, 30 fps, 4x MSAA (not the FXAA default), crf 23, ultrafast, side camera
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

// FXAA alone on real frames rendered without multisampling (the copy restores the input each time)
void BM_FxaaOnly(benchmark::State& state) {
  VideoSettings s = g->settings;
  s.samples = 0;
  s.fxaa = true;
  std::vector<std::vector<std::uint8_t>> frames;
  mjrRect vp{0, 0, 0, 0};
  {
    GlContext gl;
    FrameComposer fc(gl, g->model.get(), g->plan, g->log, s);
    vp = fc.sceneViewport();
    for (int i = 0; i < 10; ++i) {
      frames.emplace_back(static_cast<size_t>(s.width) * s.height * 3);
      fc.buildScene(i * 30);
      fc.render();
      fc.readBottomUp(frames.back().data());
    }
  }
  Fxaa fxaa(s.width, s.height);
  std::vector<std::uint8_t> work(frames[0].size());
  size_t i = 0;
  long edges = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::copy(frames[i % frames.size()].begin(), frames[i % frames.size()].end(), work.begin());
    ++i;
    state.ResumeTiming();
    fxaa.apply(work.data(), {vp.left, vp.bottom, vp.width, vp.height});
    edges += fxaa.lastEdgePixels();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["edge_px"] = static_cast<double>(edges) / std::max<size_t>(1, i);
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

double processCpu() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);  // all threads: llvmpipe's rasterisers and the encoder included
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// the headline comparison, measured fairly on a shared machine: batches of bare frames and of
// pipeline frames alternate, so changes in background load hit both alike
void BM_BareVsPipeline(benchmark::State& state) {
  const VideoSettings& s = g->settings;
  GlContext gl;
  FrameComposer bare(gl, g->model.get(), g->plan, g->log, s);
  FrameComposer full(gl, g->model.get(), g->plan, g->log, s);
  // the alternative anti-aliasing: no multisampling, FXAA on the encoder thread (render.fxaa)
  VideoSettings sf = s;
  sf.samples = 0;
  sf.fxaa = true;
  FrameComposer bare_noaa(gl, g->model.get(), g->plan, g->log, sf);
  FrameComposer fx(gl, g->model.get(), g->plan, g->log, sf);
  VideoEncoderSettings es;
  es.width = s.width, es.height = s.height, es.fps = s.fps, es.crf = s.crf, es.preset = s.preset;
  auto async = std::make_unique<AsyncVideoEncoder>(tmpMp4() + ".a.mp4", es);
  auto inl = std::make_unique<VideoEncoder>(tmpMp4() + ".i.mp4", es);
  auto afx = std::make_unique<AsyncVideoEncoder>(tmpMp4() + ".f.mp4", es, 3, frameFilter(sf, fx));
  std::vector<std::uint8_t> rgb(static_cast<size_t>(s.width) * s.height * 3);
  bare.buildScene(bare.frameCount() / 3);
  bare_noaa.buildScene(bare_noaa.frameCount() / 3);
  const int batch = 12;
  double wall[5] = {0, 0, 0, 0, 0}, cpu[5] = {0, 0, 0, 0, 0};
  int kf = 0;
  long frames = 0;
  int k = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    for (int mode = 0; mode < 5; ++mode) {
      const auto w0 = Clock::now();
      const double c0 = processCpu();
      for (int i = 0; i < batch; ++i) {
        if (mode == 0 || mode == 3) {
          FrameComposer& b = mode == 0 ? bare : bare_noaa;
          b.renderer().render(b.sceneViewport());
          b.renderer().readPixelsBottomUp(rgb.data());
          continue;
        }
        if (mode == 4) {
          fx.buildScene(kf++ % fx.frameCount());
          fx.render();
          fx.readBottomUp(afx->acquire());
          afx->submit();
          continue;
        }
        full.buildScene(k++ % full.frameCount());
        full.render();
        if (mode == 1) {
          full.readBottomUp(rgb.data());
          inl->addFrame(rgb.data(), true);
        } else {
          full.readBottomUp(async->acquire());
          async->submit();
        }
      }
      if (mode == 2) async->drain();  // the batch's frames are encoded within its time
      if (mode == 4) afx->drain();
      wall[mode] += std::chrono::duration<double>(Clock::now() - w0).count();
      cpu[mode] += processCpu() - c0;
    }
    frames += batch;
  }
  async->finish();
  inl->finish();
  afx->finish();
  std::remove((tmpMp4() + ".a.mp4").c_str());
  std::remove((tmpMp4() + ".i.mp4").c_str());
  std::remove((tmpMp4() + ".f.mp4").c_str());
  state.counters["bare_noaa_fps"] = frames / wall[3];
  state.counters["fxaa_fps"] = frames / wall[4];
  state.counters["bare_noaa_cpu_ms"] = 1000 * cpu[3] / frames;
  state.counters["fxaa_cpu_ms"] = 1000 * cpu[4] / frames;
  state.counters["bare_fps"] = frames / wall[0];
  state.counters["inline_fps"] = frames / wall[1];
  state.counters["async_fps"] = frames / wall[2];
  state.counters["bare_cpu_ms"] = 1000 * cpu[0] / frames;
  state.counters["inline_cpu_ms"] = 1000 * cpu[1] / frames;
  state.counters["async_cpu_ms"] = 1000 * cpu[2] / frames;
}

// keeps each benchmark's fps for the closing comparison
class Reporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> fps;
  std::map<std::string, double> paired;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      auto it = r.counters.find("fps");
      if (it != r.counters.end()) fps[r.benchmark_name()] = it->second;
      if (r.counters.count("bare_fps")) {
        for (const auto& [k, v] : r.counters) paired[k] = v;
      }
    }
  }
};

}  // namespace
}  // namespace tiltwing

std::string loadAverage() {
  std::FILE* f = std::fopen("/proc/loadavg", "r");
  char buf[64] = "unknown";
  if (f) {
    if (!std::fgets(buf, sizeof(buf), f)) std::snprintf(buf, sizeof(buf), "unknown");
    std::fclose(f);
  }
  std::string s = buf;
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

int main(int argc, char** argv) {
  using namespace tiltwing;
  benchmark::Initialize(&argc, argv);
  Setup setup;
  const std::string model = argc > 1 ? argv[1] : std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";
  setup.model = loadModel(model);
  if (argc > 3) {
    setup.plan = readPlanCsv(argv[2]);
    setup.log = readSimCsv(argv[3]);
  } else {
    setup.plan = testing_flight::plan();
    setup.log = testing_flight::log(setup.plan);
  }
  setup.settings.progress = false;
  // the baseline is the "with anti-aliasing": 4x MSAA; BareVsPipeline adds the FXAA default
  setup.settings.samples = 4;
  setup.settings.fxaa = false;
  // overrides for exploring the trade-offs (the headline numbers use the defaults)
  if (const char* v = std::getenv("TILTWING_BENCH_SAMPLES")) setup.settings.samples = std::atoi(v);
  if (const char* v = std::getenv("TILTWING_BENCH_PRESET")) setup.settings.preset = v;
  g = &setup;
  const double min_time = 3.0;  // seconds per benchmark: enough frames for a steady rate
  benchmark::RegisterBenchmark("BareVsPipeline", BM_BareVsPipeline)->Iterations(16)->UseRealTime();
  benchmark::RegisterBenchmark("BareRenderRead", BM_BareRenderRead)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("BuildScene", BM_BuildScene)->MinTime(1.0)->UseRealTime();
  benchmark::RegisterBenchmark("ComposeFrame", BM_ComposeFrame)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("EncodeOnly", BM_EncodeOnly)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("FxaaOnly", BM_FxaaOnly)->MinTime(1.0)->UseRealTime();
  benchmark::RegisterBenchmark("Pipeline", BM_Pipeline)->Arg(0)->MinTime(min_time)->UseRealTime();
  benchmark::RegisterBenchmark("Pipeline", BM_Pipeline)->Arg(1)->MinTime(min_time)->UseRealTime();
  Reporter rep;
  {
    GlContext gl;
    std::printf("model %s; GL_RENDERER %s; %u hardware threads; load average %s\n", model.c_str(),
                gl.renderer().c_str(), std::thread::hardware_concurrency(), loadAverage().c_str());
  }
  const VideoSettings& s = setup.settings;
  std::printf("settings: %dx%d, %d fps, MSAA %dx, shadows off, reflections off, camera %s, x264 preset %s crf %d,"
              " strip charts %s, overlay %s\n", s.width, s.height, s.fps, s.samples, s.camera.c_str(),
              s.preset.c_str(), s.crf, s.strip_charts ? "on" : "off", s.overlay ? "on" : "off");
  benchmark::RunSpecifiedBenchmarks(&rep);
  if (!rep.paired.empty()) {
    auto& p = rep.paired;
    const double bare = p["bare_fps"];
    std::printf("\nalternating batches of 12 frames, 16 rounds (same scene, same process):\n");
    std::printf("  bare mjr_render + mjr_readPixels     : %5.1f fps  (%.1f ms CPU per frame, all threads)\n", bare,
                p["bare_cpu_ms"]);
    std::printf("  end-to-end, encode on render thread  : %5.1f fps  (%.1f ms CPU per frame) = %.0f%% of bare\n",
                p["inline_fps"], p["inline_cpu_ms"], 100 * p["inline_fps"] / bare);
    std::printf("  end-to-end, encode on second thread  : %5.1f fps  (%.1f ms CPU per frame) = %.0f%% of bare\n",
                p["async_fps"], p["async_cpu_ms"], 100 * p["async_fps"] / bare);
    const double best = std::max(p["inline_fps"], p["async_fps"]);
    std::printf("  targets: pipeline >= 85%% of bare: %s;  pipeline >= 30 fps: %s\n",
                best >= 0.85 * bare ? "met" : "MISSED", best >= 30 ? "met" : "MISSED");
    std::printf("anti-aliasing by FXAA instead (render.samples: 0, render.fxaa: true), same rounds:\n");
    std::printf("  bare, no multisampling               : %5.1f fps  (%.1f ms CPU per frame)\n", p["bare_noaa_fps"],
                p["bare_noaa_cpu_ms"]);
    std::printf("  end-to-end + FXAA, second thread     : %5.1f fps  (%.1f ms CPU per frame) = %.0f%% of the MSAA "
                "bare rate, %.0f%% of its own bare rate\n", p["fxaa_fps"], p["fxaa_cpu_ms"], 100 * p["fxaa_fps"] / bare,
                100 * p["fxaa_fps"] / p["bare_noaa_fps"]);
    std::printf("  targets with FXAA: pipeline >= 85%% of its bare rate: %s;  pipeline >= 30 fps: %s\n",
                p["fxaa_fps"] >= 0.85 * p["bare_noaa_fps"] ? "met" : "MISSED", p["fxaa_fps"] >= 30 ? "met" : "MISSED");
    std::printf("  load average at the end: %s\n", loadAverage().c_str());
  }
  benchmark::Shutdown();
  return 0;
}
