#pragma once
// Polyline helpers: cumulative arc length, uniform resampling and thinning.
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

using Polyline = std::vector<Eigen::Vector3d>;

/// Arc length (same unit as the points) from the first point to each point.
std::vector<double> cumulativeArcLength(const Polyline& points);

/// Distance from a point to the nearest point of the polyline (infinite for an empty one).
double distanceToPolyline(const Eigen::Vector3d& point, const Polyline& line);

struct NearestOnPolyline {
  double distance = INFINITY;  // to the nearest point of the polyline
  double arc = 0.0;            // of that point, from the first point
};

/// The nearest point of `line`, with `arcs` = cumulativeArcLength(line) given by the caller (so
/// that many points against one line measure it once). Every segment is tried.
NearestOnPolyline nearestOnPolyline(const Eigen::Vector3d& point, const Polyline& line, const std::vector<double>& arcs);

/// Points every `spacing` along the polyline, first and last included (the last spacing may be
/// shorter). Throws std::invalid_argument for fewer than 2 points or zero length.
Polyline resampleUniform(const Polyline& points, double spacing);

/// Every `n`-th point from the first (n 0 taken as 1).
Polyline everyNthPoint(const Polyline& points, size_t n);

}  // namespace flexnav
