// The AHRS's building blocks: the accelerometer low-pass and the gyro bias Kalman filter.
#include <cmath>

#include <gtest/gtest.h>

#include "core/common/units.h"
#include "core/orientation/butterworth_lowpass.h"
#include "core/orientation/gyro_bias_filter.h"

using namespace flexnav;

TEST(ButterworthLowpass, StartsSettledAndDampsMotionMoreThanAFirstOrderFilter) {
  const double period = 1.0 / 285.714, tau = 3.0;
  ButterworthLowpass<1> lp(tau);
  const Eigen::Matrix<double, 1, 1> one = Eigen::Matrix<double, 1, 1>::Constant(9.81);
  EXPECT_NEAR(lp.filter(one, period)(0), 9.81, 1e-12);
  EXPECT_NEAR(lp.filter(one, period)(0), 9.81, 1e-12);
  // A 1 Hz, 5 m/s^2 sway on top of gravity: a first-order filter of the same tau leaves about
  // 5 / (2 pi tau) = 0.27 m/s^2; the second-order one far less.
  ButterworthLowpass<1> sway(tau);
  double first_order = 9.81, worst2 = 0.0, worst1 = 0.0;
  for (int i = 0; i < 20 * 286; ++i) {
    const double t = i * period;
    const Eigen::Matrix<double, 1, 1> x = Eigen::Matrix<double, 1, 1>::Constant(9.81 + 5.0 * std::sin(2 * kPi * t));
    const double y = sway.filter(x, period)(0);
    first_order += (1.0 - std::exp(-period / tau)) * (x(0) - first_order);
    if (t > 10.0) {
      worst2 = std::max(worst2, std::abs(y - 9.81));
      worst1 = std::max(worst1, std::abs(first_order - 9.81));
    }
  }
  EXPECT_GT(worst1, 0.2);
  EXPECT_LT(worst2, 0.05);
}

TEST(GyroBiasFilter, LearnsTheBiasAtRestAndInMotionFromTheCorrections) {
  const double period = 0.01;
  GyroBiasFilter at_rest({}, 3.0);
  const Eigen::Vector3d bias(0.01, -0.005, 0.003);
  for (int i = 0; i < 300; ++i) at_rest.update(Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(), {true, true, bias}, period);
  EXPECT_LT((at_rest.bias() - bias).norm(), 0.03 * bias.norm());  // 3 s: 99 % learnt
  // At rest without a field a rotation about gravity could hide in the rate: only the horizontal
  // components are learnt (level: x and y).
  GyroBiasFilter without_field({}, 3.0);
  for (int i = 0; i < 300; ++i)
    without_field.update(Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(), {true, false, bias}, period);
  EXPECT_LT((without_field.bias() - bias).head<2>().norm(), 0.03 * bias.norm());
  EXPECT_NEAR(without_field.bias().z(), 0.0, 1e-12);
  // In motion, level, with the corrections exactly undoing the horizontal drift of a 0.5 deg/s
  // bias error: the horizontal components are learnt, slowly (VQF: 0.1 deg/s steady-state std).
  GyroBiasFilter moving({}, 3.0);
  const Eigen::Vector3d error(0.5 * kDegToRad, -0.5 * kDegToRad, 0.0);
  for (int i = 0; i < 6000; ++i) {
    const Eigen::Vector2d correction = -(error - moving.bias()).head<2>();
    moving.update(Eigen::Matrix3d::Identity(), correction, RestRate{}, period);
  }
  EXPECT_LT((moving.bias() - error).head<2>().norm(), 0.1 * (error.norm()));
  EXPECT_NEAR(moving.bias().z(), 0.0, 1e-9);  // vertical: not observable from the accelerometer
}
