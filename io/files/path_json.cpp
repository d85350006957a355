#include "io/files/path_json.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/bounded_json.h"
#include "io/files/csv_rows.h"
#include "io/files/csv_table.h"
#include "io/files/input_paths.h"
#include "io/files/slicer_markups.h"
#include "io/files/text_format.h"

namespace flexnav {

namespace {

Eigen::Vector3d pointOf(const nlohmann::json& p) {
  if (!p.is_array() || p.size() != 3) throw std::invalid_argument("every point must be [x, y, z]");
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

Polyline checked(Polyline points) {
  for (const Eigen::Vector3d& v : points)
    if (!v.allFinite()) throw std::invalid_argument("a point is not finite");
  if (points.size() < 2) throw std::invalid_argument("a path needs at least 2 points");
  return points;
}

Polyline pointsOfMarkupsCurve(const nlohmann::json& j) {
  if (!j.contains("markups") || !j.at("markups").is_array() || j.at("markups").empty())
    throw std::invalid_argument("no 'markups' list");
  const nlohmann::json& markup = j.at("markups").front();
  if (markup.value("type", "") != "Curve" && markup.value("type", "") != "ClosedCurve")
    throw std::invalid_argument("the markup is a " + markup.value("type", std::string("markup without a type")) + ", not a Curve");
  Polyline points;
  for (const auto& point : markup.at("controlPoints")) points.push_back(pointOf(point.at("position")));
  return points;
}

Polyline pointsOfCsv(const std::string& path) {
  const CsvTable table = CsvTable::read(path);
  const std::vector<size_t> c = table.columns({"x", "y", "z"});
  Polyline points;
  for (size_t r = 0; r < table.rows(); ++r) points.emplace_back(table.value(r, c[0]), table.value(r, c[1]), table.value(r, c[2]));
  return points;
}

}  // namespace

Polyline readPathJson(const std::string& path) {
  std::ifstream in = openInput(path);
  try {
    const nlohmann::json j = parseJson(in);
    if (!j.contains("points") || !j.at("points").is_array())
      throw std::invalid_argument("no 'points' array");
    Polyline points;
    for (const auto& p : j.at("points")) points.push_back(pointOf(p));
    return checked(std::move(points));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

Polyline readPlannedPath(const std::string& path) {
  if (!endsWith(path, ".mrk.json") && !endsWith(path, ".csv")) return readPathJson(path);
  const bool csv = endsWith(path, ".csv");
  Polyline points = csv ? pointsOfCsv(path) : Polyline();  // the table's errors name the file
  const std::string text = csv ? std::string() : fileText(path);
  try {
    return checked(csv ? std::move(points) : pointsOfMarkupsCurve(parseJson(text)));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

namespace {

std::string markupsCurveText(const Polyline& points) {
  nlohmann::json control_points = nlohmann::json::array();
  for (size_t i = 0; i < points.size(); ++i)
    control_points.push_back({{"id", std::to_string(i + 1)}, {"label", "P-" + std::to_string(i + 1)},
                              {"position", {points[i].x(), points[i].y(), points[i].z()}}, {"positionStatus", "defined"}});
  return slicerMarkups("Curve", "LPS", std::move(control_points)).dump(2) + "\n";
}

std::string pointsCsvText(const Polyline& points) {
  CsvRows rows("x,y,z", points.size());
  for (const Eigen::Vector3d& p : points) {
    rows.fixed(p.x(), 4).fixed(p.y(), 4).fixed(p.z(), 4);
    rows.endRow();
  }
  return rows.str();
}

std::string pathJsonText(const Polyline& points) {
  nlohmann::json list = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) list.push_back({p.x(), p.y(), p.z()});
  return nlohmann::json{{"n", points.size()}, {"points", list}}.dump() + "\n";
}

}  // namespace

void writePlannedPath(const std::string& path, const Polyline& points) {
  try {
    checked(points);
  } catch (const std::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  writeFileAtomically(path, endsWith(path, ".mrk.json") ? markupsCurveText(points)
                            : endsWith(path, ".csv")    ? pointsCsvText(points)
                                                        : pathJsonText(points));
}

}  // namespace flexnav
