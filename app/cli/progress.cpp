#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace ringcal::cli {

ProgressLine::ProgressLine() : tty_(::isatty(STDERR_FILENO) != 0) {}
ProgressLine::~ProgressLine() {
  Done();
}

void ProgressLine::Update(const std::string& stage, double fraction) {
  if (!tty_) return;
  std::fprintf(stderr, "\r\033[K[%3d%%] %s", static_cast<int>(fraction * 100 + 0.5), stage.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::Done() {
  if (tty_ && shown_) std::fprintf(stderr, "\r\033[K");
  shown_ = false;
}

}  // namespace ringcal::cli
