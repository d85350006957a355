#pragma once
// How accurate a registration is at its targets, as a user without the truth estimates it and as
// the truth (a simulated rig's) says: the FLE estimated from the FRE (Fitzpatrick, West and
// Maurer 1998: E[FRE^2] = (1 - 2/N) FLE^2), the TRE it predicts at each target
// (predictedTre_mm), and the true TRE against the true transform.
#include <vector>

#include <Eigen/Geometry>

#include "core/registration/registration.h"

namespace flexnav {

struct RegistrationAccuracy {
  int fiducials = 0;                  // 0: composed of other registrations
  double fre_rms_mm = 0.0;
  double predicted_tre_rms_mm = 0.0;  // over the targets
  double true_tre_rms_mm = 0.0;       // over the same targets, against the true transform
  double true_tre_max_mm = 0.0;
};

/// The FLE (RMS of the 3D error) that `fiducials` fiducials with this FRE imply:
/// FLE^2 = FRE^2 N / (N - 2), N - 2 taken as at least 1.
double fleFromFre_mm(double fre_rms_mm, size_t fiducials);

/// `registration` of `fiducials` (its moving points) at `targets` (moving frame), against the
/// true moving-to-fixed transform. Throws std::invalid_argument for no targets.
RegistrationAccuracy accuracyAtTargets(const RegistrationResult& registration, const std::vector<Eigen::Vector3d>& fiducials,
                                       const Eigen::Isometry3d& true_moving_to_fixed,
                                       const std::vector<Eigen::Vector3d>& targets);

/// Two registrations into one frame F, A to F and C to F, composed into `a_to_c`; `targets` in A.
/// Its predicted TRE adds each registration's squared predicted TRE at the target where that
/// registration's fiducials are (in A, and at its true place in C); its true TRE is against
/// `true_a_to_c`. Throws std::invalid_argument for no targets.
RegistrationAccuracy composedAccuracyAtTargets(const RegistrationResult& a_to_f, const std::vector<Eigen::Vector3d>& a_fiducials,
                                               const RegistrationResult& c_to_f, const std::vector<Eigen::Vector3d>& c_fiducials,
                                               const Eigen::Matrix4d& a_to_c, const Eigen::Isometry3d& true_a_to_c,
                                               const std::vector<Eigen::Vector3d>& targets);

}  // namespace flexnav
