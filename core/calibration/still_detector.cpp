#include "core/calibration/still_detector.h"

#include <algorithm>

namespace flexnav {

std::vector<bool> detectStill(const std::vector<Eigen::Vector3d>& samples,
                              const StillDetectorSettings& settings) {
  const int n = static_cast<int>(samples.size());
  const int half = std::max(1, settings.window / 2);
  std::vector<bool> still(n, false);
  if (n < 2 * half + 1) return still;
  // Running sums give every window's variance in O(n).
  std::vector<Eigen::Vector3d> sum(n + 1, Eigen::Vector3d::Zero()), sum_sq(n + 1, Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) {
    sum[i + 1] = sum[i] + samples[i];
    sum_sq[i + 1] = sum_sq[i] + samples[i].cwiseProduct(samples[i]);
  }
  std::vector<double> variance(n);
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - half), hi = std::min(n, i + half + 1);
    const double count = hi - lo;
    const Eigen::Vector3d mean = (sum[hi] - sum[lo]) / count;
    variance[i] = ((sum_sq[hi] - sum_sq[lo]) / count - mean.cwiseProduct(mean)).cwiseMax(0.0).sum();
  }
  std::vector<double> sorted = variance;
  std::nth_element(sorted.begin(), sorted.begin() + n / 4, sorted.end());
  const double threshold = settings.factor * std::max(sorted[n / 4], 1e-300);
  for (int i = 0; i < n; ++i) still[i] = variance[i] <= threshold;
  return still;
}

}  // namespace flexnav
