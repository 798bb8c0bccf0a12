// locosim — terminal progress bar (see progress_bar.h).
#include "cli/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace locosim {

ProgressBar::ProgressBar(bool enabled) : shown_(enabled && isatty(STDERR_FILENO)) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double fraction) {
  if (!shown_) return;
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 40;
  const int filled = percent * kWidth / 100;
  char bar[kWidth + 1];
  for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '-';
  bar[kWidth] = '\0';
  std::fprintf(stderr, "\r[%s] %3d %%", bar, percent);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (!shown_ || last_percent_ < 0) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  last_percent_ = -1;
}

}  // namespace locosim
