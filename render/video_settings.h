// Settings of a rendered flight video (the scenario's `render:` section), their validation and
// the playback speed factor.
#pragma once

#include <stdexcept>
#include <string>

#include "render/flight_scenery.h"

namespace tiltwing {

/// Invalid render settings (exit code 2 at the command line); the message names the field.
class RenderSettingsError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Everything renderVideo() can be told; the defaults make a 1280x720 30 fps side-view video.
struct VideoSettings {
  int width = 1280;                 // frame width [px]; even (H.264 yuv420p), 16..3840
  int height = 720;                 // frame height [px]; even, 16..2160
  int fps = 30;                     // frames per second of playback, 1..120
  std::string camera = "side";      // side | chase | wide (alias: fixed)
  int crf = 23;                     // x264 quality: 0 lossless .. 51 worst (18 visually lossless)
  std::string preset = "ultrafast"; // x264 speed/size: ultrafast costs ~4.6 ms a 720p frame here against
                                    // veryfast's ~10.7 ms (files ~2.7x larger, ~3 Mbit/s at crf 23)
  int samples = 0;                  // multisample anti-aliasing (4 = 4x MSAA); 0 = off. On llvmpipe 4x MSAA
                                    // halves the frame rate (18 against 35 fps at 720p here)
  bool fxaa = true;                 // post-process anti-aliasing of the 3D view on the encoder thread (render/fxaa.h):
                                    // keeps 720p in real time here, with edges close to 4x MSAA's
  double speed = 0;                 // playback speed factor (2 = twice real time); 0 = auto
  double auto_max_duration_s = 60;  // auto speed: smallest 1-1.5-2-3-4-5-6-8 factor keeping the video this short
  double max_duration_s = 0;        // stop the video after this long [s]; 0 = whole flight
  bool strip_charts = true;         // V, altitude and i_w charts along the bottom
  bool overlay = true;              // text overlay (time, V, altitude, i_w, alpha_e, T, M, controller)
  bool progress = true;             // progress bar with ETA on stderr
  bool threaded_encode = true;      // encode on a second thread, overlapping the next render
  std::string controller = "tracking";  // controller name shown in the overlay
  std::string title = "tiltwing transition";  // shown top right
  ScenerySettings scenery;          // path, tube, trail, thrust arrow, markers
};

/// Throws RenderSettingsError naming the first invalid field (as render.<field>).
void validateVideoSettings(const VideoSettings& s);

/// The playback speed factor for a flight of `flight_s` seconds: s.speed, or the auto choice.
double playbackSpeed(const VideoSettings& s, double flight_s);

/// Most frames a video may have: an hour of video at 30 fps.
constexpr double kMaxVideoFrames = 108000;

/// The number of frames of the video of a `flight_s`-second flight, as a double (it may be huge).
double videoFrames(const VideoSettings& s, double flight_s);

/// Throws RenderSettingsError, naming the speed as `speed_name` (an option or render.speed), if the
/// video of a `flight_s`-second flight would have more than kMaxVideoFrames frames (or not a finite count).
void checkVideoFrames(const VideoSettings& s, double flight_s, const std::string& speed_name);

}  // namespace tiltwing
