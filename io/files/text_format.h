#pragma once
// printf-style formatting into a std::string (CSV rows, report lines).
#include <string>

namespace flexnav {

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace flexnav
