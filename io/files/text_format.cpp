#include "io/files/text_format.h"

#include <cstdarg>
#include <cstdio>
#include <vector>

namespace flexnav {

std::string formatted(const char* format, ...) {
  va_list args;
  va_start(args, format);
  va_list again;
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::vector<char> buffer(n > 0 ? n + 1 : 1);
  std::vsnprintf(buffer.data(), buffer.size(), format, again);
  va_end(again);
  return std::string(buffer.data(), n > 0 ? n : 0);
}

}  // namespace flexnav
