#include "core/orientation/gyro_bias_filter.h"

#include <Eigen/LU>

#include "core/common/units.h"

namespace flexnav {

namespace {
constexpr double kStdGrowth_radps = 0.1 * kDegToRad;  // per forgetting time (VQF)
}  // namespace

GyroBiasFilter::GyroBiasFilter(const GyroBiasSettings& settings, double tau_acc_s)
    : settings_(settings),
      p_(Eigen::Matrix3d::Identity() * settings.sigma_init_radps * settings.sigma_init_radps),
      r_lp_(tau_acc_s) {}

void GyroBiasFilter::update(const Eigen::Matrix3d& sensor_to_level, const Eigen::Vector2d& correction_radps,
                            const RestRate& rest, double period_s) {
  const Eigen::Matrix<double, 2, 3> r = sensor_to_level.topRows<2>();
  Eigen::Matrix<double, 8, 1> now;
  now << r.row(0).transpose(), r.row(1).transpose(), r * bias_;
  const Eigen::Matrix<double, 8, 1> lp = r_lp_.filter(now, period_s);
  grow(period_s);
  if (rest.at_rest && rest.with_field) {
    correct<3>(Eigen::Matrix3d::Identity(), rest.mean_radps - bias_, measurementNoise(settings_.sigma_rest_radps, period_s));
    return;
  }
  if (rest.at_rest) {
    correct<2>(r, r * (rest.mean_radps - bias_), measurementNoise(settings_.sigma_rest_radps, period_s));
    return;
  }
  Eigen::Matrix<double, 2, 3> r_lp;
  r_lp << lp.segment<3>(0).transpose(), lp.segment<3>(3).transpose();
  // The correction undoes the drift, so the drift is minus the correction.
  const Eigen::Vector2d drift_lp = lp.tail<2>() - correction_radps;
  correct<2>(r_lp, drift_lp - r_lp * bias_, measurementNoise(settings_.sigma_motion_radps, period_s));
}

double GyroBiasFilter::processNoise(double period_s) const {
  return kStdGrowth_radps * kStdGrowth_radps * period_s / settings_.forgetting_s;
}

// The measurement noise whose steady-state covariance, with processNoise(), is steady_sigma^2.
double GyroBiasFilter::measurementNoise(double steady_sigma, double period_s) const {
  const double p = steady_sigma * steady_sigma;
  return p * p / processNoise(period_s) + p;
}

void GyroBiasFilter::grow(double period_s) {
  const double cap = settings_.sigma_init_radps * settings_.sigma_init_radps;
  for (int i = 0; i < 3; ++i)
    if (p_(i, i) < cap) p_(i, i) += processNoise(period_s);
}

template <int Rows>
void GyroBiasFilter::correct(const Eigen::Matrix<double, Rows, 3>& h, Eigen::Matrix<double, Rows, 1> error,
                             double noise) {
  error = error.cwiseMax(-settings_.max_step_error_radps).cwiseMin(settings_.max_step_error_radps);
  Eigen::Matrix<double, Rows, Rows> s = h * p_ * h.transpose();
  s.diagonal().array() += noise;
  const Eigen::Matrix<double, 3, Rows> k = p_ * h.transpose() * s.inverse();
  bias_ = (bias_ + k * error).cwiseMax(-settings_.max_bias_radps).cwiseMin(settings_.max_bias_radps);
  p_ -= k * h * p_;
}

}  // namespace flexnav
