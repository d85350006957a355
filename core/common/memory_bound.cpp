#include "core/common/memory_bound.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace flexnav {

std::string bytesText(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
  int unit = 0;
  while (bytes >= 999.5 && unit < 5) {
    bytes /= 1000.0;
    ++unit;
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.3g %s", bytes, units[unit]);
  return text;
}

void checkMemoryBound(const std::string& what, double bytes, double limit_bytes) {
  if (!(bytes <= limit_bytes))  // NaN (an input beyond any bound) is over too
    throw std::invalid_argument(what + " needs " + (std::isfinite(bytes) ? bytesText(bytes) : "unbounded memory") +
                                ", over the " + bytesText(limit_bytes) + " limit");
}

}  // namespace flexnav
