#pragma once
// Whether a pose from outside can be believed, one check for every source (a tracker over
// OpenIGTLink, a PLUS sequence, a pose CSV, a recording's base record): finite, rigid (a float
// matrix is orthonormal to 1e-7; a zero or scaled one is not, though Eigen turns it into a unit
// quaternion), within 1 km of the tracker's origin (mm). Nothing that fails it is used or recorded.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/samples.h"

namespace flexnav {

constexpr double kMaxTrackedDistance_mm = 1e6;  // a tracker's frame spans a room, not a kilometre
constexpr double kRigidTolerance = 1e-3;        // on R^T R - I, det R - 1, the quaternion's norm

enum class PoseFault { kNone, kNotFinite, kTooFar, kNotRigid };

/// A 4x4 transform, mm: its first fault in the order finite, within 1 km, rigid (the rotation
/// orthonormal with determinant +1 within 1e-3 and the bottom row 0 0 0 1).
PoseFault transformFault(const Eigen::Matrix4d& matrix);
/// A position (mm) and a quaternion not yet normalised: finite, within 1 km, of unit length within 1e-3.
PoseFault poseFault(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& orientation);

/// "a value is not finite", "more than 1 km from the origin (mm expected)", "not rigid (...)".
const char* poseFaultText(PoseFault fault);

/// The pose of a transform without fault (its rotation normalised as a quaternion).
Pose poseOfTransform(const Eigen::Matrix4d& matrix);

}  // namespace flexnav
