// Encoding on a second thread: the render thread hands over frames through a small ring of
// preallocated buffers, so rendering the next frame overlaps encoding the last.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/video_encoder.h"

namespace tiltwing {

/// A VideoEncoder driven by a worker thread. Frames are RGB24 in OpenGL's bottom-up order.
class AsyncVideoEncoder {
 public:
  /// Work done on each frame, in place, on the worker thread before it is encoded (e.g. FXAA).
  using FrameFilter = std::function<void(std::uint8_t* rgb)>;
  /// Opens the encoder (errors are thrown here) and starts the worker with `depth` buffers.
  AsyncVideoEncoder(const std::string& path, const VideoEncoderSettings& settings, int depth = 3,
                    FrameFilter filter = nullptr);
  /// Stops the worker; without finish() the output is discarded.
  ~AsyncVideoEncoder();
  AsyncVideoEncoder(const AsyncVideoEncoder&) = delete;
  AsyncVideoEncoder& operator=(const AsyncVideoEncoder&) = delete;

  /// A free buffer of width*height*3 bytes to fill; blocks while all are queued. Rethrows a
  /// worker error (e.g. OutputError for a full disk).
  std::uint8_t* acquire();
  /// Queues the buffer last returned by acquire() for encoding.
  void submit();
  /// Waits until every submitted frame is encoded; rethrows errors.
  void drain();
  /// Waits for the queue to drain, then finishes the file (rename into place); rethrows errors.
  void finish();
  int framesSubmitted() const { return submitted_; }

 private:
  void run();
  void rethrow();
  VideoEncoder enc_;
  FrameFilter filter_;
  std::vector<std::vector<std::uint8_t>> buffers_;
  std::vector<int> free_, queue_;  // buffer indices
  int current_ = -1, submitted_ = 0;
  bool stop_ = false, busy_ = false;
  std::exception_ptr error_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::thread worker_;
};

}  // namespace tiltwing
