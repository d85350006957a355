#pragma once
// Eigen vectors and matrices as JSON arrays: [x, y, z] and [[row], [row], [row]].
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace flexnav {

nlohmann::json vectorJson(const Eigen::Vector3d& v);
nlohmann::json matrixJson(const Eigen::Matrix3d& m);
/// Throws std::invalid_argument "'what' must hold 3 numbers".
Eigen::Vector3d vectorFromJson(const nlohmann::json& j, const std::string& what);
/// Throws std::invalid_argument "'what' must be 3 rows of 3" (or a row's vectorFromJson error).
Eigen::Matrix3d matrixFromJson(const nlohmann::json& j, const std::string& what);

}  // namespace flexnav
