#include "core/orientation/ahrs.h"

#include <algorithm>
#include <cmath>

#include "core/common/units.h"

namespace flexnav {

namespace {

double gainFor(double tau_s, double period_s) { return 1.0 - std::exp(-period_s / tau_s); }

// To [-pi, pi]; the angles here are sums or differences of two such angles.
double wrapAngle(double a) { return a > kPi ? a - 2.0 * kPi : a < -kPi ? a + 2.0 * kPi : a; }

Eigen::Quaterniond aboutUp(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

// The rotation by `rate` held for `duration_s`.
Eigen::Quaterniond turnBy(const Eigen::Vector3d& rate, double duration_s) {
  const double angle = rate.norm() * duration_s;
  if (angle <= 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate / rate.norm()));
}

// The smallest rotation that turns `v` to point up (in closed form: FromTwoVectors costs more).
Eigen::Quaterniond levelling(const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = v.normalized();
  const double w = std::sqrt(std::max(0.0, 0.5 * (u.z() + 1.0)));
  if (w < 1e-6) return Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // upside down: half a turn about x
  return Eigen::Quaterniond(w, 0.5 * u.y() / w, -0.5 * u.x() / w, 0.0);
}

}  // namespace

Ahrs::Ahrs(const AhrsSettings& settings)
    : settings_(settings), accel_lp_(settings.tau_acc_s), bias_filter_(settings.bias, settings.tau_acc_s) {}

Eigen::Quaterniond Ahrs::orientation() const {
  // The gyro's output lags the motion by its filter delay: turn on by the rate over that delay.
  return (aboutUp(heading_offset_) * q6_ * turnBy(rate_, settings_.gyro_delay_s)).normalized();
}

void Ahrs::update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag,
                  double period_s) {
  if (!started_) {
    gyro_q_ = levelling(accel);
    q6_ = gyro_q_;
    gyro_lp_ = gyro;
    accel_sensor_lp_ = accel;
    started_ = true;
  } else {
    integrateGyro(gyro - bias_filter_.bias(), period_s);
  }
  const Eigen::Vector2d correction = correctInclination(accel, period_s);
  if (mag.allFinite() && mag.squaredNorm() > 0.0) correctHeading(undelayedField(mag, rate_), period_s);
  detectRest(gyro, accel, period_s);
  bias_filter_.update(q6_.toRotationMatrix(), correction / period_s, atRest(), gyro_lp_, period_s);
}

void Ahrs::integrateGyro(const Eigen::Vector3d& rate, double period_s) {
  // The sample's rate over the period before it: a MEMS gyro's output is the rate averaged by
  // its low-pass filter (on BROAD this beats the mean of both ends, 2.34 against 2.42 deg).
  rate_ = rate;
  gyro_q_ = (gyro_q_ * turnBy(rate, period_s)).normalized();
  q6_ = level_q_ * gyro_q_;
}

// Returns the correction's rotation vector about the level frame's horizontal axes.
Eigen::Vector2d Ahrs::correctInclination(const Eigen::Vector3d& accel, double period_s) {
  // Filtered in the gyro frame, which the corrections do not turn, so the filter's state stays valid.
  const Eigen::Vector3d accel_lp = level_q_ * accel_lp_.filter(gyro_q_ * accel, period_s);
  const Eigen::Quaterniond level = levelling(accel_lp);
  level_q_ = (level * level_q_).normalized();
  q6_ = level_q_ * gyro_q_;
  return 2.0 * level.vec().head<2>();  // small angles
}

Eigen::Vector3d Ahrs::undelayedField(const Eigen::Vector3d& mag, const Eigen::Vector3d& rate) const {
  // The field was measured mag_delay_s ago; since then the sensor turned by about rate * delay,
  // so in today's sensor frame the field reads turned back by that rotation.
  return turnBy(rate, settings_.mag_delay_s).conjugate() * mag;
}

void Ahrs::correctHeading(const Eigen::Vector3d& mag, double period_s) {
  const Eigen::Vector3d m = q6_ * mag;  // z is up here, heading free
  if (fieldDisturbed(m, period_s)) return;
  // The field's horizontal part must point north (+y): the heading offset that makes it so.
  const double measured = std::atan2(m.x(), m.y());
  if (!heading_started_) {
    heading_offset_ = measured;
    heading_started_ = true;
  }
  // Converge fast at the start, then filter slowly.
  field_time_s_ += period_s;
  const double tau = field_time_s_ < 2.0 ? 0.2 : settings_.tau_mag_s;
  heading_offset_ = wrapAngle(heading_offset_ + gainFor(tau, period_s) * wrapAngle(measured - heading_offset_));
}

bool Ahrs::fieldDisturbed(const Eigen::Vector3d& m, double period_s) {
  const double norm = m.norm();
  const double dip = std::asin(std::clamp(-m.z() / norm, -1.0, 1.0));
  if (field_norm_ == 0.0) {
    field_norm_ = norm;
    field_dip_ = dip;
  }
  const bool different = std::abs(norm - field_norm_) > settings_.field_tolerance * field_norm_ ||
                         std::abs(dip - field_dip_) > settings_.dip_tolerance_deg * kDegToRad;
  disturbed_time_s_ = different ? disturbed_time_s_ + period_s : 0.0;
  if (different && disturbed_time_s_ >= settings_.new_field_s) {  // a lasting change: the new normal
    field_norm_ = norm;
    field_dip_ = dip;
    disturbed_time_s_ = 0.0;
  }
  disturbed_ = different && disturbed_time_s_ > 0.0;
  if (disturbed_) return true;
  field_norm_ += gainFor(60.0, period_s) * (norm - field_norm_);
  field_dip_ += gainFor(60.0, period_s) * (dip - field_dip_);
  return false;
}

void Ahrs::detectRest(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double period_s) {
  const double k = gainFor(0.5, period_s);
  gyro_lp_ += k * (gyro - gyro_lp_);
  accel_sensor_lp_ += k * (accel - accel_sensor_lp_);
  const bool steady = (gyro - gyro_lp_).norm() < settings_.rest_gyro_radps &&
                      gyro_lp_.norm() < settings_.bias.max_bias_radps &&  // a steady rate above it is a turn
                      (accel - accel_sensor_lp_).norm() < settings_.rest_accel_mps2;
  rest_time_s_ = steady ? rest_time_s_ + period_s : 0.0;
}

}  // namespace flexnav
