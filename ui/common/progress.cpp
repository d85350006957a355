#include "ui/common/progress.h"

#include <cmath>
#include <cstdio>

#include <unistd.h>

#include "io/process/stop_request.h"

namespace flexnav {

std::function<void(double)> terminalProgress(const char* label) {
  const bool terminal = ::isatty(STDERR_FILENO);
  return [label, terminal, shown = -1](double fraction) mutable {
    throwIfStopRequested();
    const int percent = static_cast<int>(std::lround(100.0 * fraction));
    if (!terminal || percent == shown) return;
    shown = percent;
    std::fprintf(stderr, "\r%s %3d%%", label, percent);
    if (fraction >= 1.0) std::fprintf(stderr, "\n");
  };
}

}  // namespace flexnav
