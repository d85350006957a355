#pragma once
// The `smooth` shape's tangent field: unit tangents at knots every `knot_spacing_mm` fitted
// jointly to every sensor's tangent and the base's, with a penalty on the tangent's second
// derivative (the change of curvature along the shaft):
//   min  sum_i |t(s_i) - m_i|^2  +  w_b^2 |t(0) - b|^2  +  (l / h)^3 sum_k |t_{k-1} - 2 t_k + t_{k+1}|^2
// t(s) linear between knots, h the knot spacing, l the smoothing length. With l well below the
// sensor spacing the fit interpolates the sensors like a cubic spline; a longer l averages sensor
// noise. The problem is linear and its matrix depends only on the arcs, so it is factorised once
// and each reconstruction is three back-substitutions; the knots are normalised afterwards.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>

#include "core/shape/shape_curve.h"

namespace flexnav {

struct TangentSmootherSettings {
  double knot_spacing_mm = 10.0;
  double smoothing_mm = 2.0;    // l above: with the path memory filling the shaft every 5 mm, 1-3 mm fit
                                // the simulator best; 5 mm leaves the live tip 15 % worse, 10 mm 55 %
  double base_weight = 10.0;    // w_b: the tracked base's tangent is far better than a sensor's
};

struct WeightedTangent {
  double arc_mm = 0.0;
  Eigen::Vector3d tangent{1, 0, 0};  // unit, world frame
  double weight = 1.0;               // 1 = as much as one sensor's tangent now
};

class TangentSmoother {
 public:
  /// Throws std::invalid_argument for no sensors, arcs outside [0, length] or a bad spacing.
  TangentSmoother(std::vector<double> sensor_arcs_mm, double length_mm, const TangentSmootherSettings& settings);

  /// `sensor_tangents[i]` at `sensor_arcs_mm[i]` and the base's at arc 0, all unit, world frame.
  std::vector<TangentKnot> smooth(const Eigen::Vector3d& base_tangent,
                                  const std::vector<Eigen::Vector3d>& sensor_tangents) const;
  /// The same with more tangents along the shaft (the path memory); factorised anew each call.
  std::vector<TangentKnot> smooth(const Eigen::Vector3d& base_tangent, const std::vector<Eigen::Vector3d>& sensor_tangents,
                                  const std::vector<WeightedTangent>& more) const;

 private:
  // The matrix is banded (knots couple only to their neighbours): no fill-reducing ordering.
  using Solver = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>>;
  // A tangent at this arc is (1 - fraction) t_knot + fraction t_{knot + 1}.
  std::pair<int, double> interpolationAt(double arc_mm) const;
  void addTangentRow(std::vector<Eigen::Triplet<double>>& entries, double arc_mm, double weight) const;
  Eigen::SparseMatrix<double> fixedNormal() const;
  void factorise(const std::vector<WeightedTangent>& more, Solver& solver) const;
  std::vector<TangentKnot> solve(const Solver& solver, const Eigen::Vector3d& base_tangent,
                                 const std::vector<Eigen::Vector3d>& sensor_tangents,
                                 const std::vector<WeightedTangent>& more) const;

  std::vector<double> sensor_arcs_mm_;
  std::vector<double> knot_arcs_mm_;
  TangentSmootherSettings settings_;
  Eigen::SparseMatrix<double> fixed_normal_;
  Solver sensors_only_;
};

}  // namespace flexnav
