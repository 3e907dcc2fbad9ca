#include "render/async_encoder.h"

#include <utility>

namespace tiltwing {

AsyncVideoEncoder::AsyncVideoEncoder(const std::string& path, const VideoEncoderSettings& s, int depth,
                                     FrameFilter filter)
    : enc_(path, s), filter_(std::move(filter)) {
  if (depth < 1) depth = 1;
  buffers_.resize(static_cast<size_t>(depth));
  for (int i = 0; i < depth; ++i) {
    buffers_[static_cast<size_t>(i)].resize(static_cast<size_t>(s.width) * s.height * 3);
    free_.push_back(i);
  }
  worker_ = std::thread([this] { run(); });
}

AsyncVideoEncoder::~AsyncVideoEncoder() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
    queue_.clear();
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void AsyncVideoEncoder::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

std::uint8_t* AsyncVideoEncoder::acquire() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return !free_.empty() || error_; });
  rethrow();
  current_ = free_.back();
  free_.pop_back();
  return buffers_[static_cast<size_t>(current_)].data();
}

void AsyncVideoEncoder::submit() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    rethrow();
    if (current_ < 0) return;
    queue_.push_back(current_);
    current_ = -1;
    ++submitted_;
  }
  cv_.notify_all();
}

void AsyncVideoEncoder::run() {
  for (;;) {
    int idx = -1;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      idx = queue_.front();
      queue_.erase(queue_.begin());
      busy_ = true;
    }
    try {
      // after a failure the frames are only recycled, so the producer sees the error and stops
      if (!error_) {
        std::uint8_t* frame = buffers_[static_cast<size_t>(idx)].data();
        if (filter_) filter_(frame);
        enc_.addFrame(frame, true);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu_);
      error_ = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      free_.push_back(idx);
      busy_ = false;
    }
    cv_.notify_all();
  }
}

void AsyncVideoEncoder::drain() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
  rethrow();
}

void AsyncVideoEncoder::finish() {
  {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
    rethrow();
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
  enc_.finish();
}

}  // namespace tiltwing
