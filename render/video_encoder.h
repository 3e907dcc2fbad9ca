// H.264 MP4 encoding with libavformat/libavcodec/libswscale, written atomically.
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace tiltwing {

/// Invalid encoder settings or an encoder that cannot be opened; the message names the setting.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Settings of the encoder.
struct VideoEncoderSettings {
  int width = 1280;                // frame width [px]; even (yuv420p)
  int height = 720;                // frame height [px]; even
  int fps = 30;                    // frames per second of playback
  std::string codec = "libx264";   // libavcodec encoder name
  int crf = 23;                    // x264 constant rate factor: 0 lossless .. 51 worst; 18-28 is usual
  std::string preset = "ultrafast"; // x264 speed/size trade-off (ultrafast .. veryslow)
  int threads = 1;                 // encoder threads; 1 leaves the other core to the renderer; 0 = auto
};

/// An MP4 being written. Frames appear in `path` only after finish() succeeds; destroyed
/// without finish(), the temporary file is removed.
class VideoEncoder {
 public:
  /// Opens the encoder and the temporary output; throws VideoError or OutputError.
  VideoEncoder(const std::string& path, const VideoEncoderSettings& settings);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Encodes one RGB24 frame of width x height; rows top-down unless `bottom_up` (OpenGL order).
  /// Throws OutputError if writing fails (e.g. a full disk).
  void addFrame(const std::uint8_t* rgb, bool bottom_up = false);
  /// Flushes the encoder, writes the trailer, closes and renames into place.
  void finish();

  int framesWritten() const;
  const std::string& path() const;
  /// The temporary name frames are written to before finish() renames it to `path`.
  static std::string tempPathFor(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiltwing
