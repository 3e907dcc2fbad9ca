// A progress bar with an ETA on stderr, for stages longer than a few seconds.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace tiltwing {

/// Redraws "label [#####.....] 45% 120/300 ETA 12 s" in place on a terminal (at most 5 times a
/// second); when the stream is not a terminal, prints a line every 10% instead.
class ProgressBar {
 public:
  /// `total` steps; `out` nullptr disables all output.
  ProgressBar(std::string label, long total, std::FILE* out = stderr);
  /// Reports `done` steps finished.
  void update(long done);
  /// Prints the final line with the elapsed time, "done" or "stopped" (also called by the destructor).
  void finish();
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Formats seconds as "42 s", "3 min 05 s" or "1 h 02 min".
  static std::string formatDuration(double seconds);

 private:
  void draw(long done, bool final);
  std::string label_;
  long total_;
  std::FILE* out_;
  bool tty_ = false, finished_ = false;
  int last_decile_ = -1;
  long done_ = 0;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace tiltwing
