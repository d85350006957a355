#include "core/shape/cradle_start.h"

#include <cmath>

#include "core/common/units.h"

namespace flexnav {

bool CradleStart::moved(const std::vector<const ImuSample*>& row, double t_s) {
  if (moved_) return true;
  if (!started_) {
    start_s_ = t_s;
    accel_sum_.assign(row.size(), Eigen::Vector3d::Zero());
    gyro_sum_.assign(row.size(), Eigen::Vector3d::Zero());
    started_ = true;
  }
  const bool settling = t_s - start_s_ < kSettle_s || settle_rows_ == 0;
  const double min_cos = std::cos(kTurn_deg * kDegToRad);
  for (size_t i = 0; i < row.size() && i < accel_sum_.size(); ++i) {
    if (settling) {
      accel_sum_[i] += row[i]->accel_mps2;
      gyro_sum_[i] += row[i]->gyro_radps;
      continue;
    }
    const Eigen::Vector3d mean_gyro = gyro_sum_[i] / settle_rows_;
    if (row[i]->accel_mps2.normalized().dot(accel_sum_[i].normalized()) < min_cos ||
        (row[i]->gyro_radps - mean_gyro).norm() > kRate_dps * kDegToRad)
      moved_ = true;
  }
  if (settling) ++settle_rows_;
  return moved_;
}

}  // namespace flexnav
