#include "core/orientation/gyro_bias_filter.h"

#include <cmath>

#include <Eigen/LU>

#include "core/common/units.h"

namespace flexnav {

namespace {
constexpr double kStdGrowth_radps = 0.1 * kDegToRad;  // per forgetting time (VQF)
}  // namespace

GyroBiasFilter::GyroBiasFilter(const GyroBiasSettings& settings, double tau_acc_s) : settings_(settings), r_lp_(tau_acc_s) {
  p_.topLeftCorner<3, 3>().diagonal().setConstant(settings.sigma_init_radps * settings.sigma_init_radps);
  // The correction starts at zero and grows as the drift passes the low-pass: so does its model.
  r_lp_.startAtZero();
}

void GyroBiasFilter::startFrom(const Eigen::Vector3d& bias, const Eigen::Matrix3d& covariance) {
  bias_ = bias;
  p_.topLeftCorner<3, 3>() = covariance;
}

void GyroBiasFilter::update(const Eigen::Matrix3d& sensor_to_level, const Eigen::Vector2d& correction_radps,
                            const RestRate& rest, double motion_share, double period_s) {
  const Eigen::Matrix<double, 2, 3> r = sensor_to_level.topRows<2>();
  Eigen::Matrix<double, 8, 1> now;
  now << r.row(0).transpose(), r.row(1).transpose(), r * bias_;
  const Eigen::Matrix<double, 8, 1> lp = r_lp_.filter(now, period_s);
  predict(sensor_to_level.row(2).transpose(), period_s);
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
  correct<2>(r_lp, drift_lp - r_lp * bias_, motion_share * measurementNoise(settings_.sigma_motion_radps, period_s));
}

// A bias error e turns the level frame about up at u . e (u: up in the sensor frame), which the
// heading offset must undo: the offset's error grows by -u . e per second.
void GyroBiasFilter::predict(const Eigen::Vector3d& up_in_sensor, double period_s) {
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f.block<1, 3>(3, 0) = -period_s * up_in_sensor.transpose();
  p_ = f * p_ * f.transpose();
  grow(period_s);
}

double GyroBiasFilter::correctHeading(const HeadingInnovation& heading) {
  const double g = heading.steady_gain, r = heading.noise_rad2;
  // The offset's random walk whose steady-state Kalman gain, with a known bias, is steady_gain.
  p_(3, 3) += r * g * g / (1.0 - g);
  Eigen::Vector4d k = p_.col(3) / (p_(3, 3) + r);
  if (heading.slow_motion) {
    p_ -= k * p_.row(3);
  } else {
    // The scale error's drift adds up over the turn; the offset keeps the low-pass's gain and
    // the bias learns nothing (Joseph form: the covariance right for any gain).
    const double sigma = std::sqrt(p_(3, 3)) + settings_.scale_error * heading.turn_rad;
    p_(3, 3) = sigma * sigma;
    k.setZero();
    k(3) = g;
    Eigen::Matrix4d a = Eigen::Matrix4d::Identity();
    a.col(3) -= k;
    p_ = a * p_ * a.transpose() + k * k.transpose() * r;
  }
  addToBias(k.head<3>() * heading.innovation_rad);
  return k(3) * heading.innovation_rad;
}

void GyroBiasFilter::startHeading(double noise_rad2) {
  p_.row(3).setZero();
  p_.col(3).setZero();
  p_(3, 3) = noise_rad2;
}

void GyroBiasFilter::restartHeading(double noise_rad2, double steady_gain) {
  startHeading(noise_rad2 * steady_gain / (1.0 - steady_gain));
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
  Eigen::Matrix<double, Rows, 4> h4 = Eigen::Matrix<double, Rows, 4>::Zero();
  h4.template leftCols<3>() = h;
  Eigen::Matrix<double, Rows, Rows> s = h4 * p_ * h4.transpose();
  s.diagonal().array() += noise;
  const Eigen::Matrix<double, 4, Rows> k = p_ * h4.transpose() * s.inverse();
  // The heading offset takes corrections from the field only (applying this one's share of it:
  // BROAD 1.88 against 1.86 deg).
  addToBias((k * error).template head<3>());
  p_ -= k * h4 * p_;
}

void GyroBiasFilter::addToBias(const Eigen::Vector3d& step) {
  bias_ = (bias_ + step).cwiseMax(-settings_.max_bias_radps).cwiseMin(settings_.max_bias_radps);
}

}  // namespace flexnav
