#include "core/shape/tangent_smoother.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

TangentSmoother::TangentSmoother(std::vector<double> sensor_arcs_mm, double length_mm,
                                 const TangentSmootherSettings& settings)
    : sensor_arcs_mm_(std::move(sensor_arcs_mm)), settings_(settings) {
  if (sensor_arcs_mm_.empty()) throw std::invalid_argument("the smooth shape needs at least one sensor");
  if (!(settings.knot_spacing_mm > 0.0) || !(length_mm > 0.0))
    throw std::invalid_argument("the smooth shape needs a positive knot spacing and length");
  for (double arc : sensor_arcs_mm_)
    if (arc < 0.0 || arc > length_mm) throw std::invalid_argument("a sensor lies outside the instrument");
  if (!(sensor_arcs_mm_.back() > 0.0))
    throw std::invalid_argument("the smooth shape needs a sensor past arc 0 (the base fixes arc 0 already)");
  const int intervals = std::max(2, static_cast<int>(std::ceil(length_mm / settings.knot_spacing_mm - 1e-9)));
  for (int k = 0; k <= intervals; ++k) knot_arcs_mm_.push_back(k * length_mm / intervals);
  fixed_normal_ = fixedNormal();
  factorise({}, sensors_only_);
}

std::pair<int, double> TangentSmoother::interpolationAt(double arc_mm) const {
  const int intervals = static_cast<int>(knot_arcs_mm_.size()) - 1;
  const double h = knot_arcs_mm_[1];
  const int k = std::clamp(static_cast<int>(arc_mm / h), 0, intervals - 1);
  return {k, std::clamp(arc_mm / h - k, 0.0, 1.0)};
}

namespace {
using Triplets = std::vector<Eigen::Triplet<double>>;
// One least-squares row's contribution to the normal equations.
void addRow(Triplets& entries, const std::vector<std::pair<int, double>>& row) {
  for (const auto& [a, wa] : row)
    for (const auto& [b, wb] : row) entries.emplace_back(a, b, wa * wb);
}
}  // namespace

void TangentSmoother::addTangentRow(std::vector<Eigen::Triplet<double>>& entries, double arc_mm, double weight) const {
  const auto [k, f] = interpolationAt(arc_mm);
  const double w = std::sqrt(weight);
  addRow(entries, {{k, w * (1.0 - f)}, {k + 1, w * f}});
}

// The sensors', the base's and the smoothing rows: the same for every reconstruction.
Eigen::SparseMatrix<double> TangentSmoother::fixedNormal() const {
  Triplets entries;
  for (double arc : sensor_arcs_mm_) addTangentRow(entries, arc, 1.0);
  addRow(entries, {{0, settings_.base_weight}});
  const int knots = static_cast<int>(knot_arcs_mm_.size());
  const double w = std::pow(settings_.smoothing_mm / knot_arcs_mm_[1], 1.5);
  for (int k = 1; k + 1 < knots; ++k) addRow(entries, {{k - 1, w}, {k, -2.0 * w}, {k + 1, w}});
  Eigen::SparseMatrix<double> normal(knots, knots);
  normal.setFromTriplets(entries.begin(), entries.end());
  return normal;
}

void TangentSmoother::factorise(const std::vector<WeightedTangent>& more, Solver& solver) const {
  if (more.empty()) {
    solver.compute(fixed_normal_);
  } else {
    Triplets entries;
    for (const WeightedTangent& m : more) addTangentRow(entries, m.arc_mm, m.weight);
    Eigen::SparseMatrix<double> extra(fixed_normal_.rows(), fixed_normal_.cols());
    extra.setFromTriplets(entries.begin(), entries.end());
    solver.compute(fixed_normal_ + extra);
  }
  if (solver.info() != Eigen::Success) throw std::invalid_argument("the smooth shape's equations are singular");
}

std::vector<TangentKnot> TangentSmoother::solve(const Solver& solver, const Eigen::Vector3d& base_tangent,
                                                const std::vector<Eigen::Vector3d>& sensor_tangents,
                                                const std::vector<WeightedTangent>& more) const {
  if (sensor_tangents.size() != sensor_arcs_mm_.size())
    throw std::invalid_argument("one tangent per sensor is needed");
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(static_cast<int>(knot_arcs_mm_.size()), 3);
  auto addTangent = [&rhs, this](double arc, const Eigen::Vector3d& tangent, double weight) {
    const auto [k, f] = interpolationAt(arc);
    rhs.row(k) += weight * (1.0 - f) * tangent.transpose();
    rhs.row(k + 1) += weight * f * tangent.transpose();
  };
  for (size_t i = 0; i < sensor_tangents.size(); ++i) addTangent(sensor_arcs_mm_[i], sensor_tangents[i], 1.0);
  for (const WeightedTangent& m : more) addTangent(m.arc_mm, m.tangent, m.weight);
  rhs.row(0) += settings_.base_weight * settings_.base_weight * base_tangent.transpose();
  const Eigen::MatrixX3d knots = solver.solve(rhs);
  std::vector<TangentKnot> result(knot_arcs_mm_.size());
  for (size_t k = 0; k < result.size(); ++k) result[k] = {knot_arcs_mm_[k], knots.row(k).transpose().normalized()};
  return result;
}

std::vector<TangentKnot> TangentSmoother::smooth(const Eigen::Vector3d& base_tangent,
                                                 const std::vector<Eigen::Vector3d>& sensor_tangents) const {
  return solve(sensors_only_, base_tangent, sensor_tangents, {});
}

std::vector<TangentKnot> TangentSmoother::smooth(const Eigen::Vector3d& base_tangent,
                                                 const std::vector<Eigen::Vector3d>& sensor_tangents,
                                                 const std::vector<WeightedTangent>& more) const {
  if (more.empty()) return smooth(base_tangent, sensor_tangents);
  Solver solver;
  factorise(more, solver);
  return solve(solver, base_tangent, sensor_tangents, more);
}

}  // namespace flexnav
