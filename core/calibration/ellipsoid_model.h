#pragma once
// The sensor calibration model: calibrated = matrix * (raw - offset).
//   paper: matrix diagonal, 1 / s_i (paper eq. 1: sum_i ((a_i - b_i) / s_i)^2 = g^2)
//   full:  matrix symmetric (scale, non-orthogonality, soft iron). A norm-only fit cannot see
//          a rotation of the sensor axes, so the symmetric (rotation-free) factor is what is
//          determined; the sensor's alignment is found later from the cradle reference, and
//          in a chain calibration the magnetometer's to its accelerometer (core/calibration/mag_alignment.h).
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

enum class EllipsoidModel { kPaper, kFull };

std::string toString(EllipsoidModel model);
/// "paper" or "full"; throws std::invalid_argument otherwise.
EllipsoidModel ellipsoidModelFromString(const std::string& name);

struct EllipsoidCalibration {
  EllipsoidModel model = EllipsoidModel::kFull;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();     // raw units
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();  // raw units -> calibrated units
  double reference_norm = 1.0;                           // |calibrated| this should be

  Eigen::Vector3d apply(const Eigen::Vector3d& raw) const { return matrix * (raw - offset); }
};

/// RMS of (|x| - mean |x|) over mean |x|: the relative norm spread, 0 for a perfect sphere.
double relativeNormSpread(const std::vector<Eigen::Vector3d>& samples);

/// Algebraic (linear least squares) ellipsoid fits, the seed of the geometric fit and its
/// baseline. The general quadric for `full`, the axis-aligned one for `paper`; scaled so that
/// calibrated norms average `reference_norm`. Throws std::invalid_argument when the samples
/// do not determine an ellipsoid (too few, one plane, one orientation).
EllipsoidCalibration fitEllipsoidAlgebraic(const std::vector<Eigen::Vector3d>& samples,
                                           EllipsoidModel model, double reference_norm);

}  // namespace flexnav
