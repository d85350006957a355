#pragma once
// The BROAD benchmark's orientation error (Laidig et al. 2021): q_err = q_est * conj(q_ref) in
// the earth frame; total = 2 acos(|w|), heading = 2 atan(|z / w|),
// inclination = 2 acos(sqrt(w^2 + z^2)); RMS in degrees over the samples that count.
#include <vector>

#include <Eigen/Geometry>

namespace flexnav {

struct OrientationErrorRms {
  double total_deg = 0.0, heading_deg = 0.0, inclination_deg = 0.0;
  int samples = 0;
};

/// `counts[i]` false (or a non-finite reference) leaves sample i out. Throws
/// std::invalid_argument when the lengths differ or no sample counts.
OrientationErrorRms orientationErrorRms(const std::vector<Eigen::Quaterniond>& estimate,
                                        const std::vector<Eigen::Quaterniond>& reference,
                                        const std::vector<bool>& counts);

/// The mean of several trials' errors (each trial weighs the same), their samples summed; zeros for none.
OrientationErrorRms meanOrientationError(const std::vector<OrientationErrorRms>& trials);

}  // namespace flexnav
