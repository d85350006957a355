#pragma once
// Ceres residuals of the geometric ellipsoid fit (paper eq. 1 as a norm error):
//   r_k = (|M (a_k - b)| - g) / g
// relative, so that data in counts, g, m/s^2 or uT weigh alike. The offset b is one parameter
// block; the matrix is a second: 3 diagonal gains (paper) or 6 entries of a symmetric matrix
// (full), stored as (m00, m11, m22, m01, m02, m12).
// And the magnetometer alignment's (core/calibration/mag_alignment.h): r_k = f_k . (R m_k) + sin(dip).
#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

namespace flexnav {

template <typename T>
void symmetricTimes(const T* m, const T* d, T* out) {
  out[0] = m[0] * d[0] + m[3] * d[1] + m[4] * d[2];
  out[1] = m[3] * d[0] + m[1] * d[1] + m[5] * d[2];
  out[2] = m[4] * d[0] + m[5] * d[1] + m[2] * d[2];
}

struct NormResidualFull {
  Eigen::Vector3d raw;
  double reference_norm;
  template <typename T> bool operator()(const T* offset, const T* m, T* r) const {
    const T d[3] = {T(raw.x()) - offset[0], T(raw.y()) - offset[1], T(raw.z()) - offset[2]};
    T c[3];
    symmetricTimes(m, d, c);
    r[0] = ceres::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / T(reference_norm) - T(1.0);
    return true;
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& raw, double reference_norm) {
    return new ceres::AutoDiffCostFunction<NormResidualFull, 1, 3, 6>(new NormResidualFull{raw, reference_norm});
  }
};

struct NormResidualPaper {
  Eigen::Vector3d raw;
  double reference_norm;
  template <typename T> bool operator()(const T* offset, const T* gain, T* r) const {
    const T c[3] = {gain[0] * (T(raw.x()) - offset[0]), gain[1] * (T(raw.y()) - offset[1]),
                    gain[2] * (T(raw.z()) - offset[2])};
    r[0] = ceres::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / T(reference_norm) - T(1.0);
    return true;
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& raw, double reference_norm) {
    return new ceres::AutoDiffCostFunction<NormResidualPaper, 1, 3, 3>(new NormResidualPaper{raw, reference_norm});
  }
};

/// f: the calibrated specific force at rest, m: the calibrated field, both of unit length;
/// parameters: R as an angle-axis (3), the dip in radians (1).
struct DipResidual {
  Eigen::Vector3d f, m;
  template <typename T> bool operator()(const T* angle_axis, const T* dip, T* r) const {
    const T m_in[3] = {T(m.x()), T(m.y()), T(m.z())};
    T turned[3];
    ceres::AngleAxisRotatePoint(angle_axis, m_in, turned);
    r[0] = T(f.x()) * turned[0] + T(f.y()) * turned[1] + T(f.z()) * turned[2] + ceres::sin(dip[0]);
    return true;
  }
  static ceres::CostFunction* create(const Eigen::Vector3d& f, const Eigen::Vector3d& m) {
    return new ceres::AutoDiffCostFunction<DipResidual, 1, 3, 1>(new DipResidual{f, m});
  }
};

}  // namespace flexnav
