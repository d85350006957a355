#include "io/files/fiducials.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/bounded_json.h"
#include "io/files/csv_table.h"
#include "io/files/input_paths.h"
#include "io/files/slicer_markups.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

std::string slurp(const std::string& path) {
  return fileText(path);
}

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  return fields;
}

double number(const std::string& text, const std::string& what) {
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(value))
    throw std::invalid_argument(what + " is not a number: '" + quotable(text) + "'");
  return value;
}

// `label,x,y,z` with a header line, columns by name.
FiducialSet readCsv(const std::string& text) {
  std::stringstream in(text);
  std::string line;
  std::vector<std::string> header;
  FiducialSet set;
  int line_number = 0;
  size_t label = 0, x = 0, y = 0, z = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = splitLine(line);
    if (header.empty()) {
      header = fields;
      auto find = [&](const char* name) -> size_t {
        for (size_t i = 0; i < header.size(); ++i)
          if (header[i] == name) return i;
        throw std::invalid_argument(std::string("missing column '") + name + "' (need label,x,y,z)");
      };
      label = find("label"), x = find("x"), y = find("y"), z = find("z");
      continue;
    }
    if (fields.size() < header.size())
      throw std::invalid_argument("line " + std::to_string(line_number) + " has too few fields");
    const std::string where = "line " + std::to_string(line_number) + ": ";
    set.labels.push_back(fields[label]);
    set.points_mm.emplace_back(number(fields[x], where + "x"), number(fields[y], where + "y"), number(fields[z], where + "z"));
  }
  return set;
}

// Slicer's markups fiducial CSV: '#' lines (CoordinateSystem among them), then
// id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID.
FiducialSet readFcsv(const std::string& text) {
  FiducialSet set;
  set.convention = AnatomicalConvention::kRas;  // the format's default before Slicer 4.11
  std::stringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.find("CoordinateSystem") != std::string::npos)
        set.convention = (line.find("LPS") != std::string::npos || line.find("= 1") != std::string::npos)
                             ? AnatomicalConvention::kLps : AnatomicalConvention::kRas;
      continue;
    }
    const std::vector<std::string> f = splitLine(line);
    if (f.size() < 12) throw std::invalid_argument("line " + std::to_string(line_number) + " has fewer than 12 fields");
    const std::string where = "line " + std::to_string(line_number) + ": ";
    set.labels.push_back(f[11]);
    set.points_mm.emplace_back(number(f[1], where + "x"), number(f[2], where + "y"), number(f[3], where + "z"));
  }
  return set;
}

// Slicer's markups JSON: {"markups": [{"coordinateSystem": "LPS", "controlPoints": [
// {"label": ..., "position": [x, y, z]}]}]}.
FiducialSet readMarkupsJson(const std::string& text) {
  const nlohmann::json j = parseJson(text);
  FiducialSet set;
  if (!j.contains("markups") || !j.at("markups").is_array() || j.at("markups").empty())
    throw std::invalid_argument("no 'markups' list");
  const nlohmann::json& markup = j.at("markups").front();
  set.convention = markup.value("coordinateSystem", "LPS") == "RAS" ? AnatomicalConvention::kRas : AnatomicalConvention::kLps;
  for (const auto& point : markup.at("controlPoints")) {
    const auto& p = point.at("position");
    if (!p.is_array() || p.size() != 3) throw std::invalid_argument("a control point's position is not [x, y, z]");
    set.labels.push_back(point.value("label", "F-" + std::to_string(set.labels.size() + 1)));
    set.points_mm.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  }
  return set;
}

constexpr double kMaxCoordinateMm = 1e6;  // a kilometre: beyond any operating room

void validate(const FiducialSet& set) {
  if (set.points_mm.empty()) throw std::invalid_argument("no fiducials in the file");
  std::set<std::string> seen;
  for (size_t i = 0; i < set.labels.size(); ++i) {
    if (set.labels[i].empty()) throw std::invalid_argument("fiducial " + std::to_string(i + 1) + " has no label");
    if (!(set.points_mm[i].cwiseAbs().maxCoeff() <= kMaxCoordinateMm))
      throw std::invalid_argument(formatted("fiducial '%s' is not a finite point within %g mm", quotable(set.labels[i]).c_str(), kMaxCoordinateMm));
    if (!seen.insert(set.labels[i]).second) throw std::invalid_argument("label '" + quotable(set.labels[i]) + "' appears twice");
  }
}

std::string conventionName(AnatomicalConvention c) { return c == AnatomicalConvention::kLps ? "LPS" : "RAS"; }

}  // namespace

FiducialSet readFiducials(const std::string& path) {
  try {
    const std::string text = slurp(path);
    FiducialSet set;
    if (endsWith(path, ".mrk.json")) set = readMarkupsJson(text);
    else if (endsWith(path, ".fcsv")) set = readFcsv(text);
    else if (endsWith(path, ".csv")) set = readCsv(text);
    else throw std::invalid_argument("unknown fiducial format (use .csv, .fcsv or .mrk.json)");
    validate(set);
    return set;
  } catch (const std::runtime_error&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

void writeFiducials(const std::string& path, const FiducialSet& set) {
  if (!endsWith(path, ".mrk.json") && !endsWith(path, ".fcsv") && !endsWith(path, ".csv"))
    throw std::invalid_argument(path + ": unknown fiducial format (use .csv, .fcsv or .mrk.json)");
  try {
    validate(set);
    if (!endsWith(path, ".mrk.json"))
      for (const std::string& label : set.labels)
        if (label.find_first_of(",\n\r") != std::string::npos)
          throw std::invalid_argument("label '" + quotable(label) + "' holds a comma or a line break, which CSV cannot keep");
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  std::string text;
  if (endsWith(path, ".mrk.json")) {
    nlohmann::json points = nlohmann::json::array();
    for (size_t i = 0; i < set.labels.size(); ++i) {
      const Eigen::Vector3d& p = set.points_mm[i];
      points.push_back({{"id", std::to_string(i + 1)}, {"label", set.labels[i]}, {"position", {p.x(), p.y(), p.z()}},
                        {"positionStatus", "defined"}});
    }
    text = slicerMarkups("Fiducial", conventionName(set.convention), std::move(points)).dump(2) + "\n";
  } else if (endsWith(path, ".fcsv")) {
    text = "# Markups fiducial file version = 4.11\n# CoordinateSystem = " + conventionName(set.convention) +
           "\n# columns = id,x,y,z,ow,ox,oy,oz,vis,sel,lock,label,desc,associatedNodeID\n";
    for (size_t i = 0; i < set.labels.size(); ++i) {
      const Eigen::Vector3d& p = set.points_mm[i];
      text += formatted("%zu,%.6f,%.6f,%.6f,0,0,0,1,1,1,0,%s,,\n", i + 1, p.x(), p.y(), p.z(), set.labels[i].c_str());
    }
  } else {
    text = "label,x,y,z\n";
    for (size_t i = 0; i < set.labels.size(); ++i) {
      const Eigen::Vector3d& p = set.points_mm[i];
      text += formatted("%s,%.6f,%.6f,%.6f\n", set.labels[i].c_str(), p.x(), p.y(), p.z());
    }
  }
  writeFileAtomically(path, text);
}

FiducialSet inConvention(const FiducialSet& set, AnatomicalConvention convention) {
  FiducialSet out = set;
  if (set.convention == AnatomicalConvention::kNone || convention == AnatomicalConvention::kNone ||
      set.convention == convention)
    return out;
  for (auto& p : out.points_mm) p = Eigen::Vector3d(-p.x(), -p.y(), p.z());
  out.convention = convention;
  return out;
}

MatchedFiducials matchByLabel(const FiducialSet& moving, const FiducialSet& fixed) {
  MatchedFiducials m;
  std::string only_moving, only_fixed;
  for (size_t i = 0; i < moving.labels.size(); ++i) {
    size_t j = 0;
    while (j < fixed.labels.size() && fixed.labels[j] != moving.labels[i]) ++j;
    if (j == fixed.labels.size()) {
      only_moving += (only_moving.empty() ? "" : ", ") + moving.labels[i];
      continue;
    }
    m.labels.push_back(moving.labels[i]);
    m.moving.push_back(moving.points_mm[i]);
    m.fixed.push_back(fixed.points_mm[j]);
  }
  for (const auto& label : fixed.labels)
    if (std::find(moving.labels.begin(), moving.labels.end(), label) == moving.labels.end())
      only_fixed += (only_fixed.empty() ? "" : ", ") + label;
  if (!only_moving.empty() || !only_fixed.empty())
    throw std::invalid_argument("labels do not match: only in moving [" + only_moving + "], only in fixed [" + only_fixed + "]");
  return m;
}

FiducialSet withLabelsOf(const FiducialSet& all, const FiducialSet& seen) {
  FiducialSet kept;
  kept.convention = all.convention;
  for (size_t k = 0; k < all.labels.size(); ++k)
    if (std::find(seen.labels.begin(), seen.labels.end(), all.labels[k]) != seen.labels.end()) {
      kept.labels.push_back(all.labels[k]);
      kept.points_mm.push_back(all.points_mm[k]);
    }
  return kept;
}

FiducialSet transformedFiducials(const FiducialSet& set, const Eigen::Isometry3d& a_to_b) {
  FiducialSet out = set;
  for (Eigen::Vector3d& p : out.points_mm) p = a_to_b * p;
  return out;
}

}  // namespace flexnav
