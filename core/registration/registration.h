#pragma once
// Point-based registration of matched fiducials (paper section 4, eqs. 10-13):
//   affine:     the paper's least squares T = B A^T (A A^T)^-1 (eq. 13), 12 parameters;
//   rigid:      rotation + translation (Umeyama 1991, reflections impossible), the default;
//   similarity: rigid + one scale (Umeyama 1991).
// With the residuals, FRE, leave-one-out errors and the predicted TRE (Fitzpatrick, West and
// Maurer 1998), because FRE says little about the error at a target.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexnav {

enum class RegistrationMode { kRigid, kSimilarity, kAffine };

std::string toString(RegistrationMode mode);
/// "rigid", "similarity" or "affine"; throws std::invalid_argument otherwise.
RegistrationMode registrationModeFromString(const std::string& name);

struct RegistrationResult {
  RegistrationMode mode = RegistrationMode::kRigid;
  Eigen::Matrix4d moving_to_fixed = Eigen::Matrix4d::Identity();
  std::vector<double> residuals_mm;      // |T m_i - f_i| per fiducial
  double fre_rms_mm = 0.0;
  std::vector<double> leave_one_out_mm;  // |T_without_i m_i - f_i|: how well the others predict i
  std::vector<std::string> warnings;
};

/// Registers `moving` onto `fixed` (matched by index; `labels` name them in messages). Throws
/// std::invalid_argument with the reason: too few points (3 rigid/similarity, 4 affine),
/// non-finite, duplicates, collinear (rigid, similarity) or coplanar (affine) configurations.
/// Warns about a fiducial whose leave-one-out error stands out (over 3x the median).
RegistrationResult registerFiducials(const std::vector<Eigen::Vector3d>& moving,
                                     const std::vector<Eigen::Vector3d>& fixed, RegistrationMode mode,
                                     const std::vector<std::string>& labels = {});

/// The transform alone, without checks or statistics.
Eigen::Matrix4d fitTransform(const std::vector<Eigen::Vector3d>& moving,
                             const std::vector<Eigen::Vector3d>& fixed, RegistrationMode mode);

/// Predicted RMS target registration error of a rigid registration at `target` (in the moving
/// frame) for fiducials with localisation error `fle_rms_mm` (RMS of the 3D error):
///   TRE^2 = FLE^2 / N (1 + 1/3 sum_k d_k^2 / f_k^2)   (Fitzpatrick, West, Maurer 1998)
/// with d_k the target's distance from the k-th principal axis of the fiducials and f_k their
/// RMS distance from it.
double predictedTre_mm(const std::vector<Eigen::Vector3d>& fiducials, const Eigen::Vector3d& target,
                       double fle_rms_mm);

struct PredictedTre {
  std::vector<double> at_targets_mm;  // predictedTre_mm at each target
  double rms_mm = 0.0;                // over the targets
};
/// The predicted TRE at several targets (moving frame); throws std::invalid_argument for none.
PredictedTre predictedTre(const std::vector<Eigen::Vector3d>& fiducials, const std::vector<Eigen::Vector3d>& targets,
                          double fle_rms_mm);
/// The points' centroid: the target when none is given. Throws std::invalid_argument for none.
Eigen::Vector3d centroidOf(const std::vector<Eigen::Vector3d>& points);

Eigen::Vector3d applyTransform(const Eigen::Matrix4d& t, const Eigen::Vector3d& p);

}  // namespace flexnav
