#pragma once
// printf-style formatting into a std::string (CSV rows, report lines), and input text fit to quote.
#include <cstddef>
#include <string>
#include <string_view>

namespace flexnav {

std::string formatted(const char* format, ...) __attribute__((format(printf, 1, 2)));

/// Whether `text` ends with `suffix` (file extensions: ".mrk.json", ".csv").
bool endsWith(const std::string& text, const std::string& suffix);

/// A piece of an input file fit to quote in a one-line error: control characters as \xNN, at
/// most `max_chars` kept (then "...").
std::string quotable(std::string_view text, std::size_t max_chars = 40);

}  // namespace flexnav
