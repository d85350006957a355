#pragma once
// When the instrument leaves its cradle: the first instant at which any sensor's accelerometer
// has turned by more than kTurn_deg from its mean direction over the first kSettle_s, or its gyro
// differs from its mean rate then by more than kRate_dps. The shape tracker takes its cradle
// reference there when that comes before the cradle time it was given, so a user need not know
// how long the instrument rested (a recording that rested 2.6 s once failed with the default 3 s).
#include <vector>

#include <Eigen/Core>

#include "core/common/samples.h"

namespace flexnav {

class CradleStart {
 public:
  static constexpr double kSettle_s = 0.5;
  static constexpr double kTurn_deg = 1.0;  // 7 times an ICM-20948's per-sample direction noise at 100 Hz
  static constexpr double kRate_dps = 3.0;  // 20 times its per-sample rate noise

  /// One row of the chain (one sample per sensor) at `t_s`; true from the first row that moved.
  bool moved(const std::vector<const ImuSample*>& row, double t_s);

 private:
  double start_s_ = 0.0;
  bool started_ = false, moved_ = false;
  int settle_rows_ = 0;
  std::vector<Eigen::Vector3d> accel_sum_, gyro_sum_;
};

}  // namespace flexnav
