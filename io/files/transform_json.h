#pragma once
// Transform files: {"matrix": [[4 rows of 4]], ...} as `flexnav register` writes them (row-major,
// moving to fixed).
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

/// Throws std::runtime_error "FILE: reason".
Eigen::Matrix4d readTransformJson(const std::string& path);
/// The same from a file's text (a recording's header); errors name `source`.
Eigen::Matrix4d parseTransformJson(const std::string& text, const std::string& source);
/// The file's text, as writeTransformJson writes it.
std::string transformJsonText(const std::string& name, const Eigen::Matrix4d& t);
void writeTransformJson(const std::string& path, const std::string& name, const Eigen::Matrix4d& t);

/// Transforms by name: FromToTo (core/registration/frame_graph.h), OpenIGTLink device names.
using NamedTransforms = std::vector<std::pair<std::string, Eigen::Matrix4d>>;
/// A "NAME=FILE" item (a --set option's value) as its name and its file's path; throws
/// std::invalid_argument "OPTION needs NAME=FILE, got 'ITEM'".
std::pair<std::string, std::string> splitNamedFile(const std::string& item, const std::string& option);

}  // namespace flexnav
