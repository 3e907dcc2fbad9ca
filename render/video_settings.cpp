#include "render/video_settings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/camera_rig.h"

namespace tiltwing {

namespace {

[[noreturn]] void bad(const std::string& field, const std::string& why) {
  throw RenderSettingsError("render." + field + ": " + why);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

void validateVideoSettings(const VideoSettings& s) {
  if (s.width < 16 || s.width > 3840 || s.width % 2) bad("width", "must be even and in [16, 3840], got " + num(s.width));
  if (s.height < 16 || s.height > 2160 || s.height % 2) {
    bad("height", "must be even and in [16, 2160], got " + num(s.height));
  }
  if (s.fps < 1 || s.fps > 120) bad("fps", "must be in [1, 120], got " + num(s.fps));
  if (s.crf < 0 || s.crf > 51) bad("crf", "must be in [0, 51], got " + num(s.crf));
  static const char* const kPresets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                         "medium",    "slow",      "slower",   "veryslow"};
  bool known = false;
  for (const char* p : kPresets) known = known || s.preset == p;
  if (!known) bad("preset", "'" + s.preset + "' is not one of ultrafast, superfast, veryfast, faster, fast, medium, "
                            "slow, slower, veryslow");
  try {
    parseCameraView(s.camera);
  } catch (const std::invalid_argument& e) {
    bad("camera", e.what());
  }
  if (s.samples < 0 || s.samples > 16) bad("samples", "must be in [0, 16], got " + num(s.samples));
  if (!std::isfinite(s.speed) || s.speed < 0 || s.speed > 1000) {
    bad("speed", "must be 0 (auto) or a factor in (0, 1000], got " + num(s.speed));
  }
  if (!std::isfinite(s.auto_max_duration_s) || s.auto_max_duration_s <= 0) {
    bad("auto_max_duration_s", "must be positive, got " + num(s.auto_max_duration_s));
  }
  if (!std::isfinite(s.max_duration_s) || s.max_duration_s < 0) {
    bad("max_duration_s", "must be 0 (whole flight) or positive, got " + num(s.max_duration_s));
  }
  const ScenerySettings& c = s.scenery;
  if (!(c.tube_exaggeration >= 0) || !std::isfinite(c.tube_exaggeration)) bad("tube_exaggeration", "must be >= 0 (0: auto)");
  if (!(c.thrust_m_per_kN > 0) || !std::isfinite(c.thrust_m_per_kN)) bad("thrust_m_per_kN", "must be positive");
  if (!(c.marker_spacing_m > 0)) bad("marker_spacing_m", "must be positive");
  if (!(c.altitude_spacing_m > 0)) bad("altitude_spacing_m", "must be positive");
}

double playbackSpeed(const VideoSettings& s, double flight_s) {
  if (s.speed > 0) return s.speed;
  // round up to a "nice" factor so the on-screen number is easy to read
  static const double kSteps[] = {1, 1.5, 2, 3, 4, 5, 6, 8};
  for (double decade = 1; decade < 1e6; decade *= 10) {
    for (double step : kSteps) {
      const double f = step * decade;
      if (flight_s / f <= s.auto_max_duration_s * (1 + 1e-9)) return f;
    }
  }
  return 1e6;
}

double videoFrames(const VideoSettings& s, double flight_s) {
  double video_s = flight_s / playbackSpeed(s, flight_s);
  if (s.max_duration_s > 0) video_s = std::min(video_s, s.max_duration_s);
  return std::floor(video_s * s.fps + 1e-9) + 1;
}

void checkVideoFrames(const VideoSettings& s, double flight_s, const std::string& speed_name) {
  const double n = videoFrames(s, flight_s);
  if (n >= 1 && n <= kMaxVideoFrames) return;
  const double speed = playbackSpeed(s, flight_s);
  const double slowest = flight_s * s.fps / (kMaxVideoFrames - 1);
  throw RenderSettingsError(speed_name + ": a playback speed of " + num(speed) + " makes the video of this " +
                            num(flight_s) + " s flight " + num(n) + " frames at " + num(s.fps) +
                            " fps, more than the limit of " + num(kMaxVideoFrames) + " (an hour at 30 fps); use a speed of at least " +
                            num(slowest) + ", or shorten the video with --video-seconds (render.max_duration_s)");
}

}  // namespace tiltwing
