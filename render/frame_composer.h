// One video frame of a flight: the posed aircraft, its scenery, the text overlay and the strip
// charts, rendered off-screen. renderVideo() and the benchmark drive it frame by frame.
#pragma once

#include <cstdint>
#include <memory>

#include "planner/plan.h"
#include "render/camera_rig.h"
#include "render/flight_log.h"
#include "render/flight_scenery.h"
#include "render/gl_context.h"
#include "render/propellers.h"
#include "render/scene_renderer.h"
#include "render/strip_charts.h"
#include "render/video_settings.h"

namespace tiltwing {

/// Composes the frames of one video. Frame k shows flight time t0 + k * speed / fps.
class FrameComposer {
 public:
  /// Validates `settings` (RenderSettingsError) and sets up the scene; needs a current GlContext.
  FrameComposer(const GlContext& gl, const mjModel* model, const Plan& plan, const FlightLog& log,
                const VideoSettings& settings);

  /// Number of frames of the video.
  int frameCount() const { return frames_; }
  /// Playback speed factor in use.
  double speed() const { return speed_; }
  /// Flight time shown by frame k [s].
  double flightTime(int k) const;
  /// Builds the scene of frame k (pose, camera, scenery, propellers); frames advance the
  /// propellers, so draw them in order.
  void buildScene(int k);
  /// Renders the built scene, then the overlay and charts on top.
  void render();
  /// Reads the frame as RGB24 in OpenGL's bottom-up row order.
  void readBottomUp(std::uint8_t* rgb) { renderer_.readPixelsBottomUp(rgb); }
  SceneRenderer& renderer() { return renderer_; }
  /// Where the 3D scene goes: the whole frame, or above the strip charts' band.
  mjrRect sceneViewport() const { return scene_vp_; }

 private:
  void drawOverlay(const FlightSample& s);
  const FlightLog& log_;
  VideoSettings s_;
  SceneRenderer renderer_;
  FlightScenery scenery_;
  PropellerSpinner props_;
  std::unique_ptr<CameraRig> rig_;
  std::unique_ptr<StripCharts> charts_;
  double speed_ = 1, t0_ = 0, t1_ = 0;
  int frames_ = 0, last_frame_ = -1;
  size_t hint_ = 0;
  mjrRect scene_vp_ = {0, 0, 0, 0};
  FlightSample now_;
};

}  // namespace tiltwing
