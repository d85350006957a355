#include "io/files/csv_rows.h"

#include <algorithm>
#include <charconv>

namespace flexnav {

namespace {

constexpr int kMaxDecimals = 17;
constexpr std::size_t kMaxNumberChars = 350;  // the longest "%.17f" of a finite double: 309 + 1 + 17 + sign

template <typename... Format>
void appendNumber(std::string& out, double value, Format... format) {
  char buffer[kMaxNumberChars];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, format...);
  out.append(buffer, result.ptr);
}

}  // namespace

CsvRows::CsvRows(std::string_view header_line, std::size_t expected_rows) {
  text_.reserve(header_line.size() + 1 + expected_rows * 8 * (header_line.size() / 2 + 1));
  text_.append(header_line);
  text_.push_back('\n');
}

void CsvRows::separate() {
  if (row_started_) text_.push_back(',');
  row_started_ = true;
}

CsvRows& CsvRows::fixed(double value, int decimals) {
  separate();
  appendNumber(text_, value, std::chars_format::fixed, std::clamp(decimals, 0, kMaxDecimals));
  return *this;
}

CsvRows& CsvRows::general(double value, int digits) {
  separate();
  appendNumber(text_, value, std::chars_format::general, std::clamp(digits, 1, kMaxDecimals));
  return *this;
}

CsvRows& CsvRows::integer(long long value) {
  separate();
  char buffer[24];
  text_.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
  return *this;
}

CsvRows& CsvRows::text(std::string_view field) {
  separate();
  text_.append(field);
  return *this;
}

void CsvRows::moveTo(std::ostream& out) {
  out.write(text_.data(), static_cast<std::streamsize>(text_.size()));
  text_.clear();
}

void CsvRows::endRow() {
  text_.push_back('\n');
  row_started_ = false;
}

}  // namespace flexnav
