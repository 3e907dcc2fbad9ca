// What `tiltwing run` renders: the scenario's `render:` section (eval/scenario_render.cpp) with the
// command line's overrides on top.
#pragma once

#include "render/figures.h"
#include "render/video_settings.h"

namespace tiltwing {

/// The render stage's settings; the defaults give the 1280x720 30 fps side-view video and figures.
struct RenderSettings {
  bool video = true;              // write transition.mp4 (render.video; --no-video turns it off)
  bool figures = true;            // write figures/*.png (render.figures; --no-figures)
  VideoSettings video_settings;   // resolution, fps, camera, quality, playback speed, ... (render/video_settings.h)
  FigureSettings figure_settings; // size of the PNG figures (render.figure_size)
};

}  // namespace tiltwing
