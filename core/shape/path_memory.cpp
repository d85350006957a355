#include "core/shape/path_memory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"

namespace flexnav {

double PathMemory::fade(const Cell& cell, double t_s) const {
  return std::exp(-std::max(0.0, t_s - cell.t_s) / settings_.fade_s);
}

namespace {

// Path arc to a cell index; arcs past 1000 km come only from a broken base track, and would
// overflow the index (once an abort in map::erase with a reversed range).
constexpr double kMaxPathArc_mm = 1e9;

long cellOf(double arc_mm, double cell_mm, double (*round_to)(double)) {
  if (!(std::abs(arc_mm) <= kMaxPathArc_mm))
    throw std::invalid_argument("the insertion depth is beyond 1000 km: the base poses are implausible");
  return static_cast<long>(round_to(arc_mm / cell_mm));
}

double nearest(double x) { return std::round(x); }
double up(double x) { return std::ceil(x); }
double down(double x) { return std::floor(x); }

}  // namespace

void PathMemory::forgetAround(long key) {
  const long reach = std::lround(settings_.forget_mm / settings_.cell_mm);
  cells_.erase(cells_.lower_bound(key - reach), cells_.upper_bound(key + reach));
}

// What the memory says the tangent at `key` is: the cell itself, else the mean of the cells on
// either side (a sensor that stays in one cell keeps that cell up to date, but not its
// neighbours: there a bending path shows). Zero when it holds too little.
Eigen::Vector3d PathMemory::heldAt(long key, double t_s, bool own_cell) const {
  auto held = [&](long k) -> Eigen::Vector3d {
    const auto found = cells_.find(k);
    if (found == cells_.end() || found->second.weight * fade(found->second, t_s) < 0.5) return Eigen::Vector3d::Zero();
    return found->second.sum.normalized();
  };
  if (own_cell) return held(key);
  const Eigen::Vector3d before = held(key - 1), after = held(key + 1);
  return before.isZero() || after.isZero() ? Eigen::Vector3d::Zero() : Eigen::Vector3d((before + after).normalized());
}

void PathMemory::observe(double t_s, double depth_mm, const std::vector<double>& arcs_mm,
                         const std::vector<Eigen::Vector3d>& tangents) {
  const double forget_cos = std::cos(settings_.forget_deg * kDegToRad);
  auto disagrees = [&](const Eigen::Vector3d& held, const Eigen::Vector3d& seen) {
    return !held.isZero() && held.dot(seen) < forget_cos;
  };
  for (size_t i = 0; i < arcs_mm.size(); ++i) {
    const long key = cellOf(arcs_mm[i] + depth_mm, settings_.cell_mm, nearest);
    if (disagrees(heldAt(key, t_s, true), tangents[i]) || disagrees(heldAt(key, t_s, false), tangents[i]))
      forgetAround(key);
    Cell& cell = cells_[key];
    const double f = fade(cell, t_s);
    cell.sum = f * cell.sum + tangents[i];
    cell.weight = f * cell.weight + 1.0;
    cell.t_s = t_s;
  }
}

std::vector<WeightedTangent> PathMemory::along(double t_s, double depth_mm, double length_mm,
                                               const std::vector<double>& sensor_arcs_mm) const {
  std::vector<WeightedTangent> held;
  const long first = cellOf(depth_mm, settings_.cell_mm, up);
  const long last = cellOf(depth_mm + length_mm, settings_.cell_mm, down);
  for (auto it = cells_.lower_bound(first); it != cells_.end() && it->first <= last; ++it) {
    const double weight = it->second.weight * fade(it->second, t_s);
    const double arc = it->first * settings_.cell_mm - depth_mm;
    const auto nearest = std::lower_bound(sensor_arcs_mm.begin(), sensor_arcs_mm.end(), arc);
    const bool near_sensor =
        (nearest != sensor_arcs_mm.end() && *nearest - arc < settings_.clear_of_sensors_mm) ||
        (nearest != sensor_arcs_mm.begin() && arc - *(nearest - 1) < settings_.clear_of_sensors_mm);
    if (weight < 0.05 || near_sensor || it->second.sum.norm() < 1e-9) continue;
    held.push_back({arc, it->second.sum.normalized(),
                    settings_.weight * std::min(1.0, weight)});
  }
  return held;
}

std::vector<WeightedTangent> combineHeld(const std::vector<WeightedTangent>& first, const std::vector<WeightedTangent>& second,
                                         double max_weight) {
  std::vector<WeightedTangent> both;
  size_t i = 0, j = 0;
  while (i < first.size() || j < second.size()) {
    if (j == second.size() || (i < first.size() && first[i].arc_mm < second[j].arc_mm - 1e-6)) { both.push_back(first[i++]); continue; }
    if (i == first.size() || second[j].arc_mm < first[i].arc_mm - 1e-6) { both.push_back(second[j++]); continue; }
    const double topping = std::clamp(max_weight - first[i].weight, 0.0, second[j].weight);
    const Eigen::Vector3d sum = first[i].weight * first[i].tangent + topping * second[j].tangent;
    if (sum.norm() > 1e-9) both.push_back({first[i].arc_mm, sum.normalized(), first[i].weight + topping});
    ++i, ++j;
  }
  return both;
}

}  // namespace flexnav
