#include "io/csv_table.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace flexnav {

namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parseNumber(const std::string& field, bool* ok) {
  const char* begin = field.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  *ok = !field.empty() && end == begin + field.size() && errno != ERANGE;
  return value;
}

}  // namespace

std::vector<std::string> splitCommaList(const std::string& list) { return splitFields(list); }

CsvTable CsvTable::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& source_name) {
  CsvTable table;
  table.source_ = source_name;
  std::stringstream in(text);
  std::string line;
  size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    if (table.header_.empty()) {
      table.header_ = splitFields(content);
      table.first_bad_field_.assign(table.header_.size(), "");
      continue;
    }
    const std::vector<std::string> fields = splitFields(content);
    if (fields.size() < table.header_.size())
      throw std::runtime_error(source_name + ":" + std::to_string(line_number) + ": expected " +
                               std::to_string(table.header_.size()) + " fields, found " +
                               std::to_string(fields.size()));
    std::vector<double> row(table.header_.size());
    for (size_t c = 0; c < row.size(); ++c) {
      bool ok = false;
      row[c] = parseNumber(fields[c], &ok);
      if (!ok && table.first_bad_field_[c].empty())
        table.first_bad_field_[c] = source_name + ":" + std::to_string(line_number) + ": column '" +
                                    table.header_[c] + "' is not a number: '" + fields[c] + "'";
    }
    table.rows_.push_back(std::move(row));
  }
  if (table.header_.empty()) throw std::runtime_error(source_name + ": empty file (no header line)");
  return table;
}

bool CsvTable::hasColumn(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

size_t CsvTable::column(const std::string& name) const { return columns({name}).front(); }

std::vector<size_t> CsvTable::columns(const std::vector<std::string>& names) const {
  std::vector<size_t> indices;
  std::string missing;
  for (const auto& name : names) {
    const auto it = std::find(header_.begin(), header_.end(), name);
    if (it == header_.end()) missing += (missing.empty() ? "" : ",") + name;
    else indices.push_back(static_cast<size_t>(it - header_.begin()));
  }
  if (!missing.empty())
    throw std::runtime_error(source_ + ": missing column(s) " + missing);
  for (size_t index : indices)
    if (!first_bad_field_[index].empty()) throw std::runtime_error(first_bad_field_[index]);
  return indices;
}

}  // namespace flexnav
