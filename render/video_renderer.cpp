#include "render/video_renderer.h"

#include <chrono>
#include <memory>
#include <vector>

#include "common/cancellation.h"
#include "render/async_encoder.h"
#include "render/fxaa.h"
#include "render/frame_composer.h"
#include "render/gl_context.h"
#include "render/progress_bar.h"
#include "render/video_encoder.h"

namespace tiltwing {

std::function<void(std::uint8_t* rgb)> frameFilter(const VideoSettings& s, const FrameComposer& frames) {
  if (!s.fxaa) return {};
  const mjrRect vp = frames.sceneViewport();
  const PixelRect region{vp.left, vp.bottom, vp.width, vp.height};
  auto fxaa = std::make_shared<Fxaa>(s.width, s.height);  // shared: std::function copies its target
  return [fxaa, region](std::uint8_t* rgb) { fxaa->apply(rgb, region); };
}

VideoReport renderVideo(const mjModel* model, const Plan& plan, const FlightLog& log, const VideoSettings& s,
                        const std::string& path) {
  validateVideoSettings(s);
  const auto start = std::chrono::steady_clock::now();
  GlContext gl;
  FrameComposer frames(gl, model, plan, log, s);
  VideoEncoderSettings es;
  es.width = s.width;
  es.height = s.height;
  es.fps = s.fps;
  es.crf = s.crf;
  es.preset = s.preset;
  es.threads = 1;  // the renderer's llvmpipe threads want the cores; one encoder thread keeps up
  const int n = frames.frameCount();
  ProgressBar bar("render " + path, n, s.progress ? stderr : nullptr);
  if (s.threaded_encode) {
    AsyncVideoEncoder enc(path, es, 3, frameFilter(s, frames));
    for (int k = 0; k < n; ++k) {
      throwIfCancelled("the video");  // unwinding removes the encoder's temporary file
      frames.buildScene(k);
      frames.render();
      frames.readBottomUp(enc.acquire());
      enc.submit();
      bar.update(k + 1);
    }
    enc.finish();
  } else {
    VideoEncoder enc(path, es);
    const auto filter = frameFilter(s, frames);
    std::vector<std::uint8_t> rgb(static_cast<size_t>(s.width) * s.height * 3);
    for (int k = 0; k < n; ++k) {
      throwIfCancelled("the video");  // unwinding removes the encoder's temporary file
      frames.buildScene(k);
      frames.render();
      frames.readBottomUp(rgb.data());
      if (filter) filter(rgb.data());
      enc.addFrame(rgb.data(), true);
      bar.update(k + 1);
    }
    enc.finish();
  }
  bar.finish();
  VideoReport r;
  r.path = path;
  r.frames = n;
  r.duration_s = static_cast<double>(n) / s.fps;
  r.speed = frames.speed();
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.fps = r.wall_s > 0 ? n / r.wall_s : 0;
  return r;
}

}  // namespace tiltwing
