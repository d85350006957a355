#include "core/registration/transform_graph.h"

#include <cctype>
#include <deque>
#include <optional>
#include <set>
#include <stdexcept>

#include <Eigen/Dense>

namespace flexnav {

namespace {

// {From, To} of "FromToTo"; none if there is no "To" between two capitalised names.
std::optional<std::pair<std::string, std::string>> fromAndTo(const std::string& name) {
  for (size_t i = 1; i + 2 < name.size(); ++i)
    if (name.compare(i, 2, "To") == 0 && std::isupper(static_cast<unsigned char>(name[i + 2])) &&
        std::isupper(static_cast<unsigned char>(name[0])))
      return std::make_pair(name.substr(0, i), name.substr(i + 2));
  return std::nullopt;
}

}  // namespace

std::pair<std::string, std::string> TransformGraph::split(const std::string& name) {
  if (const auto parts = fromAndTo(name)) return *parts;
  throw std::invalid_argument("transform name '" + name + "' is not FromToTo (e.g. InstrumentToTracker)");
}

bool TransformGraph::isTransformName(const std::string& name) { return fromAndTo(name).has_value(); }

NamedTransform NamedTransform::inverse() const {
  const auto [from, to] = TransformGraph::split(name);
  return {to + "To" + from, matrix.inverse()};
}

void TransformGraph::set(const NamedTransform& transform) {
  const auto [a, b] = split(transform.name);
  const Eigen::Matrix4d& a_to_b = transform.matrix;
  if (!a_to_b.allFinite() || std::abs(a_to_b.topLeftCorner<3, 3>().determinant()) < 1e-12)
    throw std::invalid_argument(transform.name + ": the transform is not invertible");
  edges_[{a, b}] = a_to_b;
  edges_[{b, a}] = a_to_b.inverse();
}

bool TransformGraph::has(const std::string& name) const {
  try {
    get(name);
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

NamedTransform TransformGraph::get(const std::string& name) const {
  const auto [from, to] = split(name);
  if (from == to) return {name, Eigen::Matrix4d::Identity()};
  // Breadth-first: the shortest chain of stored transforms.
  std::map<std::string, Eigen::Matrix4d> reached = {{from, Eigen::Matrix4d::Identity()}};
  std::deque<std::string> queue = {from};
  while (!queue.empty()) {
    const std::string frame = queue.front();
    queue.pop_front();
    for (const auto& [edge, transform] : edges_) {
      if (edge.first != frame || reached.count(edge.second)) continue;
      reached[edge.second] = transform * reached[frame];
      if (edge.second == to) return {name, reached[edge.second]};
      queue.push_back(edge.second);
    }
  }
  throw std::invalid_argument("no chain of transforms from " + from + " to " + to);
}

std::vector<std::string> TransformGraph::frames() const {
  std::set<std::string> names;
  for (const auto& [edge, transform] : edges_) names.insert(edge.first);
  return {names.begin(), names.end()};
}

}  // namespace flexnav
