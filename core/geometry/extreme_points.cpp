#include "core/geometry/extreme_points.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace flexnav {

std::vector<Eigen::Vector3d> farthestAlong(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<Eigen::Vector3d>& directions) {
  if (points.empty()) throw std::invalid_argument("no points to pick the farthest of");
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f high = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (const Eigen::Vector3f& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Eigen::Vector3d centre = 0.5 * (low + high).cast<double>();
  std::vector<Eigen::Vector3d> farthest;
  for (const Eigen::Vector3d& direction : directions) {
    const Eigen::Vector3d d = direction.normalized();
    const auto far = std::max_element(points.begin(), points.end(), [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
      return (a.cast<double>() - centre).dot(d) < (b.cast<double>() - centre).dot(d);
    });
    farthest.push_back(far->cast<double>());
  }
  return farthest;
}

}  // namespace flexnav
