#include "io/files/eigen_json.h"

#include <stdexcept>

namespace flexnav {

nlohmann::json vectorJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json matrixJson(const Eigen::Matrix3d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

Eigen::Vector3d vectorFromJson(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument("'" + what + "' must hold 3 numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Eigen::Matrix3d matrixFromJson(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument("'" + what + "' must be 3 rows of 3");
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) m.row(r) = vectorFromJson(j[r], what).transpose();
  return m;
}

}  // namespace flexnav
