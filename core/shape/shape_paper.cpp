#include "core/shape/shape_paper.h"

#include <stdexcept>

#include <Eigen/Geometry>
#include <unsupported/Eigen/Splines>

namespace flexnav {

std::vector<CentrelineSample> splineCentreline(const Eigen::Vector3d& base_mm, const Eigen::Vector3d& base_normal,
                                               const std::vector<double>& arcs_mm,
                                               const std::vector<Eigen::Vector3d>& positions_mm,
                                               double length_mm, double step_mm) {
  if (arcs_mm.empty() || arcs_mm.size() != positions_mm.size())
    throw std::invalid_argument("the paper's shape needs one position per sensor");
  const int n = static_cast<int>(arcs_mm.size()) + 1;
  Eigen::Matrix3Xd points(3, n);
  Eigen::RowVectorXd params(n);
  points.col(0) = base_mm;
  params(0) = 0.0;
  for (int i = 1; i < n; ++i) {
    if (!(arcs_mm[i - 1] > params(i - 1) * arcs_mm.back()))
      throw std::invalid_argument("the paper's shape needs every sensor past arc 0, in increasing arcs");
    points.col(i) = positions_mm[i - 1];
    params(i) = arcs_mm[i - 1] / arcs_mm.back();
  }
  using Spline3 = Eigen::Spline<double, 3>;
  const Spline3 spline = Eigen::SplineFitting<Spline3>::Interpolate(points, std::min(3, n - 1), params);
  const double last = arcs_mm.back();
  const std::vector<double> arcs = sampleArcs(length_mm, step_mm);
  std::vector<Eigen::Vector3d> positions, tangents;
  for (double arc : arcs) {
    const Eigen::Matrix<double, 3, 2> d = spline.derivatives(std::min(arc, last) / last, 1).matrix();
    tangents.push_back(d.col(1).normalized());
    positions.push_back(d.col(0) + std::max(0.0, arc - last) * tangents.back());  // straight past the last sensor
  }
  return framedSamples(arcs, positions, tangents, base_normal);
}

}  // namespace flexnav
