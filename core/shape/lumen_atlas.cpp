#include "core/shape/lumen_atlas.h"

#include <cmath>

namespace flexnav {

namespace {
constexpr double kMaxPathArc_mm = 1e9;  // beyond: a broken base track (as the path memory)
}  // namespace

void LumenAtlas::observe(double t_s, const std::vector<double>& path_arcs_mm, const std::vector<Eigen::Vector3d>& tangents) {
  for (size_t i = 0; i < path_arcs_mm.size(); ++i) {
    if (!(std::abs(path_arcs_mm[i]) <= kMaxPathArc_mm)) continue;
    const long key = std::lround(path_arcs_mm[i] / cell_mm_);
    auto [cell, added] = cells_.try_emplace(key);
    if (added) cell->second.first_s = t_s;
    if (t_s - cell->second.first_s <= first_pass_s_) cell->second.sum += tangents[i];
  }
}

Eigen::Vector3d LumenAtlas::at(double path_arc_mm) const {
  if (!(std::abs(path_arc_mm) <= kMaxPathArc_mm)) return Eigen::Vector3d::Zero();
  const double u = path_arc_mm / cell_mm_;
  const long below = static_cast<long>(std::floor(u));
  const auto a = cells_.find(below), b = cells_.find(below + 1);
  if (a == cells_.end() || b == cells_.end()) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d mixed = (1.0 - (u - below)) * a->second.sum.normalized() + (u - below) * b->second.sum.normalized();
  return mixed.norm() < 1e-9 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(mixed.normalized());
}

}  // namespace flexnav
