#pragma once
// Numeric CSV tables (docs/command_line.md): optional leading '#' comment lines, one header
// line, columns found by header name, extra columns ignored.
#include <string>
#include <string_view>
#include <vector>

namespace flexnav {

class CsvTable {
 public:
  /// Reads a whole file; throws std::runtime_error naming the file and line on malformed input
  /// (no header, a row with too few fields). A field that is not a number is reported when its
  /// column is asked for, so text in extra columns does no harm. "nan" reads as NaN.
  static CsvTable read(const std::string& path);
  static CsvTable parse(const std::string& text, const std::string& source_name);

  size_t rows() const { return rows_; }
  /// Index of a column by name; throws naming the missing columns if absent, or the first field
  /// of the column that is not a number.
  size_t column(const std::string& name) const;
  bool hasColumn(const std::string& name) const;
  /// Indices of several columns; the error lists every missing one.
  std::vector<size_t> columns(const std::vector<std::string>& names) const;
  double value(size_t row, size_t column) const { return values_[row * header_.size() + column]; }
  const std::vector<std::string>& header() const { return header_; }
  const std::string& source() const { return source_; }  // the file's name, for errors

 private:
  void addRow(std::string_view line, size_t line_number);

  std::string source_;
  std::vector<std::string> header_;
  std::vector<double> values_;  // row-major, header_.size() per row
  size_t rows_ = 0;
  std::vector<std::string> first_bad_field_;  // per column: "" or "FILE:LINE: ..." message
};

/// Splits "a,b,c" into names (used for --columns).
std::vector<std::string> splitCommaList(const std::string& list);

}  // namespace flexnav
