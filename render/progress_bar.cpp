#include "render/progress_bar.h"

#include <algorithm>

#include <unistd.h>

namespace tiltwing {

using Clock = std::chrono::steady_clock;

ProgressBar::ProgressBar(std::string label, long total, std::FILE* out)
    : label_(std::move(label)), total_(std::max(total, 1L)), out_(out), start_(Clock::now()), last_draw_(start_) {
  tty_ = out_ && ::isatty(::fileno(out_));
}

ProgressBar::~ProgressBar() { finish(); }

std::string ProgressBar::formatDuration(double s) {
  char buf[48];
  if (s < 0) s = 0;
  if (s < 60) {
    std::snprintf(buf, sizeof(buf), "%.0f s", s);
  } else if (s < 3600) {
    std::snprintf(buf, sizeof(buf), "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%d h %02d min", static_cast<int>(s) / 3600, static_cast<int>(s) % 3600 / 60);
  }
  return buf;
}

void ProgressBar::update(long done) {
  done_ = std::clamp(done, 0L, total_);
  if (!out_ || finished_) return;
  const auto now = Clock::now();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(200)) return;
    last_draw_ = now;
    draw(done_, false);
  } else {
    const int decile = static_cast<int>(10 * done_ / total_);
    if (decile == last_decile_ || decile == 10) return;
    last_decile_ = decile;
    draw(done_, false);
  }
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (out_) draw(done_, true);
}

void ProgressBar::draw(long done, bool final) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double frac = static_cast<double>(done) / total_;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(frac * kWidth);
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  std::string tail;
  if (final) {
    // finished early (an error or an interrupt unwound past the loop): say so instead of "done"
    tail = (done >= total_ ? "done in " : "stopped after ") + formatDuration(elapsed);
  } else if (done > 0) {
    tail = "ETA " + formatDuration(elapsed / frac - elapsed);
  } else {
    tail = "ETA --";
  }
  std::fprintf(out_, "%s%s [%s] %3d%% %ld/%ld %s%s", tty_ ? "\r" : "", label_.c_str(), bar.c_str(),
               static_cast<int>(100 * frac), done, total_, tail.c_str(), tty_ ? "\033[K" : "");
  if (!tty_ || final) std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace tiltwing
