#pragma once
// Shapes and true centrelines taken into another frame (the tracker's into the model's through
// the registration, and back): points moved, the centreline's frames turned.
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/centreline.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

/// `a_to_b` takes the shapes' points from their frame A into B.
std::vector<TimedShape> transformedShapes(std::vector<TimedShape> shapes, const Eigen::Isometry3d& a_to_b);
std::vector<TruthCentreline> transformedCentrelines(std::vector<TruthCentreline> truth, const Eigen::Isometry3d& a_to_b);

}  // namespace flexnav
