#pragma once
// CSV text built fast: std::to_chars gives the digits printf's "%.Nf" and "%.Ng" give, without
// printf's format parsing and a string allocated per row (a 57k-row trial or a 120 s chain is
// hundreds of thousands of numbers). Fields of a row are separated by commas as they come.
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

namespace flexnav {

class CsvRows {
 public:
  explicit CsvRows(std::string_view header_line, std::size_t expected_rows = 0);

  CsvRows& fixed(double value, int decimals);  // "%.{decimals}f"
  CsvRows& general(double value, int digits);  // "%.{digits}g"
  CsvRows& integer(long long value);
  CsvRows& text(std::string_view field);       // as given: no quoting (FlexNav's fields have no commas)
  void endRow();

  const std::string& str() const { return text_; }
  /// Writes what has been built so far and forgets it (long exports stay small in memory).
  void moveTo(std::ostream& out);

 private:
  void separate();
  std::string text_;
  bool row_started_ = false;
};

}  // namespace flexnav
