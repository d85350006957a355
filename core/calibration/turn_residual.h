#pragma once
// The gyroscope alignment's Ceres residual (core/calibration/gyro_alignment.h): the directions
// held before a turn (up, field), turned by the rates integrated through the gyroscope's matrix g
// (9 entries, row-major), against those held after; 6 residuals, unit vectors' differences.
#include <vector>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Core>

namespace flexnav {

struct TurnResidual {
  std::vector<Eigen::Vector3d> rates;
  std::vector<double> periods_s;
  Eigen::Vector3d up_before, field_before, up_after, field_after;

  template <typename T>
  bool operator()(const T* g, T* residual) const {
    T q[4] = {T(1), T(0), T(0), T(0)};  // body at the turn's start <- body now
    for (size_t j = 0; j < rates.size(); ++j) {
      T step[3], dq[4], next[4];
      for (int r = 0; r < 3; ++r)
        step[r] = (g[3 * r] * rates[j].x() + g[3 * r + 1] * rates[j].y() + g[3 * r + 2] * rates[j].z()) * periods_s[j];
      ceres::AngleAxisToQuaternion(step, dq);
      ceres::QuaternionProduct(q, dq, next);
      for (int k = 0; k < 4; ++k) q[k] = next[k];
    }
    const T inverse[4] = {q[0], -q[1], -q[2], -q[3]};
    predict(inverse, up_before, up_after, residual);
    predict(inverse, field_before, field_after, residual + 3);
    return true;
  }

  template <typename T>
  static void predict(const T* inverse, const Eigen::Vector3d& before, const Eigen::Vector3d& after, T* residual) {
    const T v[3] = {T(before.x()), T(before.y()), T(before.z())};
    T turned[3];
    ceres::UnitQuaternionRotatePoint(inverse, v, turned);
    for (int r = 0; r < 3; ++r) residual[r] = turned[r] - after[r];
  }

  static ceres::CostFunction* create(const TurnResidual& turn) {
    return new ceres::AutoDiffCostFunction<TurnResidual, 6, 9>(new TurnResidual(turn));
  }
};

}  // namespace flexnav
