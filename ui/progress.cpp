#include "ui/progress.h"

#include <cstdio>

#include <unistd.h>

namespace flexnav {

std::function<void(double)> terminalProgress(const char* label) {
  if (!::isatty(STDERR_FILENO)) return {};
  return [label](double fraction) {
    std::fprintf(stderr, "\r%s %3.0f%%", label, 100.0 * fraction);
    if (fraction >= 1.0) std::fprintf(stderr, "\n");
  };
}

}  // namespace flexnav
