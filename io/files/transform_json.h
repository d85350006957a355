#pragma once
// Transform files: {"matrix": [[4 rows of 4]], ...} as `flexnav register` writes them (row-major,
// moving to fixed).
#include <string>

#include <Eigen/Core>

namespace flexnav {

/// Throws std::runtime_error "FILE: reason".
Eigen::Matrix4d readTransformJson(const std::string& path);
/// The same from a file's text (a recording's header); errors name `source`.
Eigen::Matrix4d parseTransformJson(const std::string& text, const std::string& source);
/// The file's text, as writeTransformJson writes it.
std::string transformJsonText(const std::string& name, const Eigen::Matrix4d& t);
void writeTransformJson(const std::string& path, const std::string& name, const Eigen::Matrix4d& t);

}  // namespace flexnav
