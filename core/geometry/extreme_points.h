#pragma once
// The points of a cloud (a surface mesh's vertices) farthest out along given directions, from
// the centre of the cloud's bounding box: fiducials spread over a body surface's front and flanks.
#include <vector>

#include <Eigen/Core>

namespace flexnav {

/// One point of `points` per direction (need not be unit), the first of the farthest; throws
/// std::invalid_argument for no points.
std::vector<Eigen::Vector3d> farthestAlong(const std::vector<Eigen::Vector3f>& points,
                                           const std::vector<Eigen::Vector3d>& directions);

}  // namespace flexnav
