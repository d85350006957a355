#pragma once
// Polyline helpers: cumulative arc length and uniform resampling.
#include <vector>

#include <Eigen/Core>

namespace flexnav {

using Polyline = std::vector<Eigen::Vector3d>;

/// Arc length (same unit as the points) from the first point to each point.
std::vector<double> cumulativeArcLength(const Polyline& points);

/// Distance from a point to the nearest point of the polyline (infinite for an empty one).
double distanceToPolyline(const Eigen::Vector3d& point, const Polyline& line);

/// Points every `spacing` along the polyline, first and last included (the last spacing may be
/// shorter). Throws std::invalid_argument for fewer than 2 points or zero length.
Polyline resampleUniform(const Polyline& points, double spacing);

}  // namespace flexnav
