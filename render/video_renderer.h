// A whole flight to an MP4: frames every 1/fps of playback time, encoded as they are rendered.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <mujoco/mujoco.h>

#include "planner/plan.h"
#include "render/flight_log.h"
#include "render/video_settings.h"

namespace tiltwing {

class FrameComposer;

/// What renderVideo() made.
struct VideoReport {
  std::string path;         // the MP4
  int frames = 0;           // frames encoded
  double duration_s = 0;    // video length [s]
  double speed = 1;         // playback speed factor used
  double wall_s = 0;        // time taken [s]
  double fps = 0;           // frames per second achieved (render + encode)
};

/// The post-process of each frame that `settings` ask for (FXAA of the 3D view, the overlay and
/// charts drawn on it included), or an empty function; safe to call from the encoder's thread.
std::function<void(std::uint8_t* rgb)> frameFilter(const VideoSettings& settings, const FrameComposer& frames);

/// Renders `log` (with `plan` drawn as path and tube) to an H.264 MP4 at `path`, atomically.
/// Creates its own OSMesa context. Throws RenderSettingsError for bad settings, GlError if
/// OpenGL fails, OutputError if the file cannot be written (e.g. a full disk).
VideoReport renderVideo(const mjModel* model, const Plan& plan, const FlightLog& log, const VideoSettings& settings,
                        const std::string& path);

}  // namespace tiltwing
