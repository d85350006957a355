#include "io/files/transform_json.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/bounded_json.h"
#include "io/files/input_paths.h"

namespace flexnav {

namespace {

Eigen::Matrix4d matrixOf(const nlohmann::json& j) {
  const nlohmann::json& m = j.at("matrix");
  if (!m.is_array() || m.size() != 4) throw std::invalid_argument("'matrix' must be 4 rows of 4");
  Eigen::Matrix4d t;
  for (int r = 0; r < 4; ++r) {
    if (!m[r].is_array() || m[r].size() != 4) throw std::invalid_argument("'matrix' must be 4 rows of 4");
    for (int c = 0; c < 4; ++c) t(r, c) = m[r][c].get<double>();
  }
  if (!t.allFinite()) throw std::invalid_argument("'matrix' holds a value that is not finite");
  // FlexNav's transforms are rigid, similar or affine: a projective bottom row is no transform of ours.
  if ((t.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
    throw std::invalid_argument("'matrix' bottom row must be 0 0 0 1 (not a projective transform)");
  return t;
}

}  // namespace

Eigen::Matrix4d readTransformJson(const std::string& path) { return parseTransformJson(fileText(path), path); }

Eigen::Matrix4d parseTransformJson(const std::string& text, const std::string& path) {
  return parseNamedTransform(text, path, "").matrix;
}

NamedTransform parseNamedTransform(const std::string& text, const std::string& source, const std::string& unnamed_as) {
  try {
    const nlohmann::json j = parseJson(text);
    NamedTransform transform{unnamed_as, matrixOf(j)};
    const auto name = j.find("name");
    if (name != j.end() && name->is_string() && TransformGraph::isTransformName(name->get<std::string>()))
      transform.name = name->get<std::string>();
    return transform;
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": " + jsonReason(e));
  }
}

NamedTransform readNamedTransform(const std::string& path, const std::string& unnamed_as) {
  return parseNamedTransform(fileText(path), path, unnamed_as);
}

std::string transformJsonText(const NamedTransform& transform) {
  const Eigen::Matrix4d& t = transform.matrix;
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({t(r, 0), t(r, 1), t(r, 2), t(r, 3)});
  return nlohmann::json({{"name", transform.name}, {"matrix", rows}}).dump(2) + "\n";
}

void writeTransformJson(const std::string& path, const NamedTransform& transform) {
  writeFileAtomically(path, transformJsonText(transform));
}

std::pair<std::string, std::string> splitNamedFile(const std::string& item, const std::string& option) {
  const std::size_t equals = item.find('=');
  if (equals == std::string::npos) throw std::invalid_argument(option + " needs NAME=FILE, got '" + item + "'");
  return {item.substr(0, equals), item.substr(equals + 1)};
}

}  // namespace flexnav
