#include "io/files/csv_table.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

#include "io/files/input_paths.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

std::string_view trim(std::string_view s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

// The next comma-separated field of `line` from `pos`, trimmed; `pos` moves past its comma
// (to npos after the last field).
std::string_view nextField(std::string_view line, size_t& pos) {
  const size_t comma = line.find(',', pos);
  const std::string_view field = trim(line.substr(pos, comma == std::string_view::npos ? std::string_view::npos : comma - pos));
  pos = comma == std::string_view::npos ? std::string_view::npos : comma + 1;
  return field;
}

std::vector<std::string> splitFields(std::string_view line) {
  std::vector<std::string> fields;
  for (size_t pos = 0; pos != std::string_view::npos;) fields.emplace_back(nextField(line, pos));
  return fields;
}

// A whole field as a number (from_chars: no locale, no allocation); "nan" and "inf" included.
bool parseNumber(std::string_view field, double& value) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return !field.empty() && error == std::errc() && end == field.data() + field.size();
}

}  // namespace

std::vector<std::string> splitCommaList(const std::string& list) { return splitFields(list); }

CsvTable CsvTable::read(const std::string& path) {
  return parse(fileText(path), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source_name) {
  CsvTable table;
  table.source_ = source_name;
  const std::string_view all(text);
  size_t line_number = 0;
  for (size_t start = 0; start < all.size();) {
    const size_t end = std::min(all.find('\n', start), all.size());
    const std::string_view content = trim(all.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (content.empty() || content[0] == '#') continue;
    if (table.header_.empty()) {
      table.header_ = splitFields(content);
      table.first_bad_field_.assign(table.header_.size(), "");
      table.values_.reserve(table.header_.size() * static_cast<size_t>(std::count(all.begin() + std::min(start, all.size()), all.end(), '\n') + 1));
      continue;
    }
    table.addRow(content, line_number);
  }
  if (table.header_.empty()) throw std::runtime_error(source_name + ": empty file (no header line)");
  return table;
}

void CsvTable::addRow(std::string_view line, size_t line_number) {
  const size_t columns = header_.size();
  size_t pos = 0, found = 0;
  for (; found < columns && pos != std::string_view::npos; ++found) {
    const std::string_view field = nextField(line, pos);
    double value = 0.0;
    if (!parseNumber(field, value) && first_bad_field_[found].empty())
      first_bad_field_[found] = source_ + ":" + std::to_string(line_number) + ": column '" + quotable(header_[found]) +
                                "' is not a number: '" + quotable(field) + "'";
    values_.push_back(value);
  }
  if (found < columns) {
    values_.resize(values_.size() - found);
    throw std::runtime_error(source_ + ":" + std::to_string(line_number) + ": expected " + std::to_string(columns) +
                             " fields, found " + std::to_string(found));
  }
  ++rows_;
}

bool CsvTable::hasColumn(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

size_t CsvTable::column(const std::string& name) const { return columns({name}).front(); }

std::vector<size_t> CsvTable::columns(const std::vector<std::string>& names) const {
  std::vector<size_t> indices;
  std::string missing;
  for (const auto& name : names) {
    // An empty name (--columns ax,,az) is missing too, never the empty header field.
    const auto it = name.empty() ? header_.end() : std::find(header_.begin(), header_.end(), name);
    if (it == header_.end()) missing += (missing.empty() ? "" : ",") + (name.empty() ? std::string("''") : name);
    else indices.push_back(static_cast<size_t>(it - header_.begin()));
  }
  if (!missing.empty())
    throw std::runtime_error(source_ + ": missing column(s) " + missing);
  for (size_t index : indices)
    if (!first_bad_field_[index].empty()) throw std::runtime_error(first_bad_field_[index]);
  return indices;
}

}  // namespace flexnav
