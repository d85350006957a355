#pragma once
// Transform files: {"name": "InstrumentToModel", "matrix": [[4 rows of 4]], ...} as `flexnav
// register` and `frames` write them (row-major, moving to fixed, From to To; register's carry
// no name).
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/registration/transform_graph.h"

namespace flexnav {

/// The matrix alone, for a caller that names it. Throws std::runtime_error "FILE: reason".
Eigen::Matrix4d readTransformJson(const std::string& path);
/// The same from a file's text; errors name `source`.
Eigen::Matrix4d parseTransformJson(const std::string& text, const std::string& source);
/// The transform with the file's "name" where that is FromToTo, else `unnamed_as` (the part the
/// caller's file plays, e.g. "InstrumentToModel"). Errors as parseTransformJson.
NamedTransform parseNamedTransform(const std::string& text, const std::string& source, const std::string& unnamed_as);
NamedTransform readNamedTransform(const std::string& path, const std::string& unnamed_as);
/// The file's text, as writeTransformJson writes it: {"name", "matrix"}.
std::string transformJsonText(const NamedTransform& transform);
void writeTransformJson(const std::string& path, const NamedTransform& transform);

/// Transforms by name: FromToTo (core/registration/transform_graph.h), OpenIGTLink device names.
using NamedTransforms = std::vector<NamedTransform>;
/// A "NAME=FILE" item (a --set option's value) as its name and its file's path; throws
/// std::invalid_argument "OPTION needs NAME=FILE, got 'ITEM'".
std::pair<std::string, std::string> splitNamedFile(const std::string& item, const std::string& option);

}  // namespace flexnav
