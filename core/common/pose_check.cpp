#include "core/common/pose_check.h"

#include <cmath>

namespace flexnav {

PoseFault transformFault(const Eigen::Matrix4d& m) {
  if (!m.allFinite()) return PoseFault::kNotFinite;
  if (m.block<3, 1>(0, 3).norm() > kMaxTrackedDistance_mm) return PoseFault::kTooFar;
  const Eigen::Matrix3d r = m.block<3, 3>(0, 0);
  const bool rigid = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kRigidTolerance &&
                     std::abs(r.determinant() - 1.0) <= kRigidTolerance &&
                     (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() <= kRigidTolerance;
  return rigid ? PoseFault::kNone : PoseFault::kNotRigid;
}

PoseFault poseFault(const Eigen::Vector3d& position_mm, const Eigen::Quaterniond& q) {
  if (!position_mm.allFinite() || !q.coeffs().allFinite()) return PoseFault::kNotFinite;
  if (position_mm.norm() > kMaxTrackedDistance_mm) return PoseFault::kTooFar;
  return std::abs(q.norm() - 1.0) <= kRigidTolerance ? PoseFault::kNone : PoseFault::kNotRigid;
}

const char* poseFaultText(PoseFault fault) {
  switch (fault) {
    case PoseFault::kNone: return "a rigid pose";
    case PoseFault::kNotFinite: return "a value is not finite";
    case PoseFault::kTooFar: return "more than 1 km from the origin (mm expected)";
    case PoseFault::kNotRigid: return "not rigid (a rotation orthonormal with determinant +1, a unit quaternion, within 1e-3)";
  }
  return "?";
}

Pose poseOfTransform(const Eigen::Matrix4d& m) {
  return Pose{m.block<3, 1>(0, 3), Eigen::Quaterniond(Eigen::Matrix3d(m.block<3, 3>(0, 0))).normalized()};
}

}  // namespace flexnav
