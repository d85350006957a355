#include "io/devices/digitizer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace flexnav {

namespace {

bool parsePoint(const std::string& line, size_t index, std::string& label, Eigen::Vector3d& p) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (fields.size() != 3 && fields.size() != 4) return false;
  const size_t first = fields.size() - 3;
  label = first == 1 ? fields[0] : "P" + std::to_string(index + 1);
  for (int k = 0; k < 3; ++k) {
    const std::string& text = fields[first + k];
    char* end = nullptr;
    p[k] = std::strtod(text.c_str(), &end);
    while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
    // The whole field: "1.5\0junk" or "2mm" is a glitch, not a coordinate.
    if (end == text.c_str() || end != text.c_str() + text.size() || !std::isfinite(p[k])) return false;
  }
  return !label.empty();
}

}  // namespace

DigitizedPoints readDigitizer(LineSource& source, int count, double idle_timeout_s) {
  DigitizedPoints result;
  while (count <= 0 || static_cast<int>(result.points.labels.size()) < count) {
    const std::optional<std::string> line = source.nextLine(idle_timeout_s);
    if (!line) break;
    if (line->empty() || (*line)[0] == '#') continue;
    std::string label;
    Eigen::Vector3d p;
    if (!parsePoint(*line, result.points.labels.size(), label, p)) {
      ++result.malformed_lines;
      continue;
    }
    // A fiducial touched again is a correction: the last touch counts (two points of one label
    // would be refused by `register`).
    const auto same = std::find(result.points.labels.begin(), result.points.labels.end(), label);
    if (same != result.points.labels.end()) {
      result.points.points_mm[static_cast<std::size_t>(same - result.points.labels.begin())] = p;
      ++result.touched_again;
      continue;
    }
    result.points.labels.push_back(label);
    result.points.points_mm.push_back(p);
  }
  return result;
}

}  // namespace flexnav
