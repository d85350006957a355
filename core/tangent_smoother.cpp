#include "core/tangent_smoother.h"

#include <cmath>
#include <stdexcept>

namespace flexnav {

TangentSmoother::TangentSmoother(std::vector<double> sensor_arcs_mm, double length_mm,
                                 const TangentSmootherSettings& settings)
    : sensor_arcs_mm_(std::move(sensor_arcs_mm)), settings_(settings) {
  if (sensor_arcs_mm_.empty()) throw std::invalid_argument("the smooth shape needs at least one sensor");
  if (!(settings.knot_spacing_mm > 0.0) || !(length_mm > 0.0))
    throw std::invalid_argument("the smooth shape needs a positive knot spacing and length");
  const int intervals = std::max(2, static_cast<int>(std::ceil(length_mm / settings.knot_spacing_mm - 1e-9)));
  const double h = length_mm / intervals;
  for (int k = 0; k <= intervals; ++k) knot_arcs_mm_.push_back(k * h);

  std::vector<Eigen::Triplet<double>> entries;
  auto addRow = [&entries](const std::vector<std::pair<int, double>>& row) {
    for (const auto& [a, wa] : row)
      for (const auto& [b, wb] : row) entries.emplace_back(a, b, wa * wb);
  };
  for (double arc : sensor_arcs_mm_) {
    if (arc < 0.0 || arc > length_mm) throw std::invalid_argument("a sensor lies outside the instrument");
    const int k = std::min(intervals - 1, static_cast<int>(arc / h));
    const double f = arc / h - k;
    knot_below_.push_back(k);
    fraction_.push_back(f);
    addRow({{k, 1.0 - f}, {k + 1, f}});
  }
  addRow({{0, settings.base_weight}});
  const double w = std::pow(settings.smoothing_mm / h, 1.5);
  for (int k = 1; k < intervals; ++k) addRow({{k - 1, w}, {k, -2.0 * w}, {k + 1, w}});
  Eigen::SparseMatrix<double> normal(intervals + 1, intervals + 1);
  normal.setFromTriplets(entries.begin(), entries.end());
  normal_equations_.compute(normal);
  if (normal_equations_.info() != Eigen::Success) throw std::invalid_argument("the smooth shape's equations are singular");
}

std::vector<TangentKnot> TangentSmoother::smooth(const Eigen::Vector3d& base_tangent,
                                                 const std::vector<Eigen::Vector3d>& sensor_tangents) const {
  if (sensor_tangents.size() != sensor_arcs_mm_.size())
    throw std::invalid_argument("one tangent per sensor is needed");
  Eigen::MatrixX3d rhs = Eigen::MatrixX3d::Zero(static_cast<int>(knot_arcs_mm_.size()), 3);
  for (size_t i = 0; i < sensor_tangents.size(); ++i) {
    rhs.row(knot_below_[i]) += (1.0 - fraction_[i]) * sensor_tangents[i].transpose();
    rhs.row(knot_below_[i] + 1) += fraction_[i] * sensor_tangents[i].transpose();
  }
  rhs.row(0) += settings_.base_weight * settings_.base_weight * base_tangent.transpose();
  const Eigen::MatrixX3d knots = normal_equations_.solve(rhs);
  std::vector<TangentKnot> result(knot_arcs_mm_.size());
  for (size_t k = 0; k < result.size(); ++k) result[k] = {knot_arcs_mm_[k], knots.row(k).transpose().normalized()};
  return result;
}

}  // namespace flexnav
