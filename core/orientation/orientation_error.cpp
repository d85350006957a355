#include "core/orientation/orientation_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"

namespace flexnav {

OrientationErrorRms orientationErrorRms(const std::vector<Eigen::Quaterniond>& estimate,
                                        const std::vector<Eigen::Quaterniond>& reference,
                                        const std::vector<bool>& counts) {
  if (estimate.size() != reference.size() || counts.size() != reference.size())
    throw std::invalid_argument("estimate and reference differ in length (" + std::to_string(estimate.size()) + " and " +
                                std::to_string(reference.size()) + " samples)");
  OrientationErrorRms r;
  double total = 0, heading = 0, inclination = 0;
  for (size_t i = 0; i < estimate.size(); ++i) {
    if (!counts[i] || !reference[i].coeffs().allFinite() || !estimate[i].coeffs().allFinite()) continue;
    const Eigen::Quaterniond e = estimate[i] * reference[i].conjugate();
    const double w = std::abs(e.w()), z = std::abs(e.z());
    const double t = 2.0 * std::acos(std::min(1.0, w));
    const double h = 2.0 * std::atan2(z, w);
    const double c = 2.0 * std::acos(std::min(1.0, std::sqrt(e.w() * e.w() + e.z() * e.z())));
    total += t * t;
    heading += h * h;
    inclination += c * c;
    ++r.samples;
  }
  if (r.samples == 0) throw std::invalid_argument("no sample counts (no movement with a valid reference)");
  r.total_deg = std::sqrt(total / r.samples) * kRadToDeg;
  r.heading_deg = std::sqrt(heading / r.samples) * kRadToDeg;
  r.inclination_deg = std::sqrt(inclination / r.samples) * kRadToDeg;
  return r;
}

OrientationErrorRms meanOrientationError(const std::vector<OrientationErrorRms>& trials) {
  OrientationErrorRms mean;
  for (const OrientationErrorRms& e : trials) {
    mean.total_deg += e.total_deg / trials.size();
    mean.heading_deg += e.heading_deg / trials.size();
    mean.inclination_deg += e.inclination_deg / trials.size();
    mean.samples += e.samples;
  }
  return mean;
}

}  // namespace flexnav
