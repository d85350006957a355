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
  for (int i = 0; i < 300; ++i) at_rest.update(Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(), {true, true, bias}, 1.0, period);
  EXPECT_LT((at_rest.bias() - bias).norm(), 0.03 * bias.norm());  // 3 s: 99 % learnt
  // At rest without a field a rotation about gravity could hide in the rate: only the horizontal
  // components are learnt (level: x and y).
  GyroBiasFilter without_field({}, 3.0);
  for (int i = 0; i < 300; ++i)
    without_field.update(Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(), {true, false, bias}, 1.0, period);
  EXPECT_LT((without_field.bias() - bias).head<2>().norm(), 0.03 * bias.norm());
  EXPECT_NEAR(without_field.bias().z(), 0.0, 1e-12);
  // In motion, level, with the corrections exactly undoing the horizontal drift of a 0.5 deg/s
  // bias error: the horizontal components are learnt, slowly (VQF: 0.1 deg/s steady-state std).
  GyroBiasFilter moving({}, 3.0);
  const Eigen::Vector3d error(0.5 * kDegToRad, -0.5 * kDegToRad, 0.0);
  for (int i = 0; i < 6000; ++i) {
    const Eigen::Vector2d correction = -(error - moving.bias()).head<2>();
    moving.update(Eigen::Matrix3d::Identity(), correction, RestRate{}, 1.0, period);
  }
  EXPECT_LT((moving.bias() - error).head<2>().norm(), 0.1 * (error.norm()));
  EXPECT_NEAR(moving.bias().z(), 0.0, 1e-9);  // vertical: not observable from the accelerometer
}

namespace {

// Level, in slow or fast motion, a 0.3 deg/s bias about up and a noise-free field: the heading
// offset's error and the bias after `seconds`.
std::pair<double, double> headingAndBiasAfter(double seconds, bool slow_motion) {
  const double period = 0.01, b = 0.3 * kDegToRad;
  GyroBiasFilter filter({}, 3.0);
  const double noise = 2.0 * std::pow(kDegToRad, 2) / period;  // AhrsSettings' 1 deg over 1 s
  filter.startHeading(noise);
  double offset_error = 0.0;
  for (int i = 0; i < seconds / period; ++i) {
    filter.update(Eigen::Matrix3d::Identity(), Eigen::Vector2d::Zero(), RestRate{}, 1.0, period);
    offset_error -= period * (filter.bias().z() - b);  // the level frame drifts, the offset lags
    offset_error += filter.correctHeading({-offset_error, noise, 1.0 - std::exp(-period / 15.0), slow_motion, 0.0});
  }
  return {offset_error, filter.bias().z()};
}

}  // namespace

TEST(GyroBiasFilter, LearnsTheBiasAboutUpFromTheHeadingInSlowMotionWithoutTrailing) {
  // A first-order heading filter of 15 s trails 0.3 x 15 = 4.5 deg behind such a bias.
  const auto [slow_heading, slow_bias] = headingAndBiasAfter(60.0, true);
  EXPECT_LT(std::abs(slow_heading) * kRadToDeg, 0.3);               // measured: 0.05
  EXPECT_NEAR(slow_bias * kRadToDeg, 0.3, 0.05);                     // 0.30
  // In fast motion the gyro's scale error drifts more than any bias: none is learnt, and the
  // heading trails as a first-order filter does.
  const auto [fast_heading, fast_bias] = headingAndBiasAfter(60.0, false);
  EXPECT_EQ(fast_bias, 0.0);
  EXPECT_NEAR(std::abs(fast_heading) * kRadToDeg, 0.3 * 15.0 * (1.0 - std::exp(-4.0)), 0.1);
}
