#include "io/files/path_json.h"
#include "io/files/bounded_json.h"
#include "io/files/input_paths.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace flexnav {

Polyline readPathJson(const std::string& path) {
  std::ifstream in = openInput(path);
  try {
    const nlohmann::json j = parseJson(in);
    if (!j.contains("points") || !j.at("points").is_array())
      throw std::invalid_argument("no 'points' array");
    Polyline points;
    for (const auto& p : j.at("points")) {
      if (!p.is_array() || p.size() != 3) throw std::invalid_argument("every point must be [x, y, z]");
      const Eigen::Vector3d v(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
      if (!v.allFinite()) throw std::invalid_argument("a point is not finite");
      points.push_back(v);
    }
    if (points.size() < 2) throw std::invalid_argument("a path needs at least 2 points");
    return points;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + jsonReason(e));
  }
}

}  // namespace flexnav
