#include "core/registration/registration_accuracy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flexnav {

namespace {

void requireTargets(const std::vector<Eigen::Vector3d>& targets) {
  if (targets.empty()) throw std::invalid_argument("a registration's accuracy needs at least one target");
}

double fleOf(const RegistrationResult& r) { return fleFromFre_mm(r.fre_rms_mm, r.residuals_mm.size()); }

}  // namespace

double fleFromFre_mm(double fre_rms_mm, size_t fiducials) {
  const double n = static_cast<double>(fiducials);
  return fre_rms_mm * std::sqrt(n / std::max(1.0, n - 2.0));
}

RegistrationAccuracy accuracyAtTargets(const RegistrationResult& registration, const std::vector<Eigen::Vector3d>& fiducials,
                                       const Eigen::Isometry3d& true_moving_to_fixed,
                                       const std::vector<Eigen::Vector3d>& targets) {
  requireTargets(targets);
  RegistrationAccuracy a;
  a.fiducials = static_cast<int>(fiducials.size());
  a.fre_rms_mm = registration.fre_rms_mm;
  a.predicted_tre_rms_mm = predictedTre(fiducials, targets, fleOf(registration)).rms_mm;
  double error = 0.0;
  for (const Eigen::Vector3d& p : targets) {
    const double e = (applyTransform(registration.moving_to_fixed, p) - true_moving_to_fixed * p).norm();
    error += e * e;
    a.true_tre_max_mm = std::max(a.true_tre_max_mm, e);
  }
  a.true_tre_rms_mm = std::sqrt(error / targets.size());
  return a;
}

RegistrationAccuracy composedAccuracyAtTargets(const RegistrationResult& a_to_f, const std::vector<Eigen::Vector3d>& a_fiducials,
                                               const RegistrationResult& c_to_f, const std::vector<Eigen::Vector3d>& c_fiducials,
                                               const Eigen::Matrix4d& a_to_c, const Eigen::Isometry3d& true_a_to_c,
                                               const std::vector<Eigen::Vector3d>& targets) {
  requireTargets(targets);
  RegistrationAccuracy a;
  double error = 0.0, predicted = 0.0;
  for (const Eigen::Vector3d& p : targets) {
    const double e = (applyTransform(a_to_c, p) - true_a_to_c * p).norm();
    error += e * e;
    a.true_tre_max_mm = std::max(a.true_tre_max_mm, e);
    predicted += std::pow(predictedTre_mm(a_fiducials, p, fleOf(a_to_f)), 2) +
                 std::pow(predictedTre_mm(c_fiducials, true_a_to_c * p, fleOf(c_to_f)), 2);
  }
  const double n = static_cast<double>(targets.size());
  a.predicted_tre_rms_mm = std::sqrt(predicted / n);
  a.true_tre_rms_mm = std::sqrt(error / n);
  return a;
}

}  // namespace flexnav
