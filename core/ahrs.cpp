#include "core/ahrs.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace flexnav {

namespace {

// No MEMS gyro has more bias than this: a steady rate above it is a turn, not rest.
constexpr double kMaxBias_radps = 0.1;

double gainFor(double tau_s, double period_s) { return 1.0 - std::exp(-period_s / tau_s); }

double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

Eigen::Quaterniond aboutUp(double angle) { return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ())); }

}  // namespace

Ahrs::Ahrs(const AhrsSettings& settings) : settings_(settings) {}

Eigen::Quaterniond Ahrs::orientation() const { return (aboutUp(heading_offset_) * q6_).normalized(); }

void Ahrs::update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag,
                  double period_s) {
  if (!started_) {
    q6_ = Eigen::Quaterniond::FromTwoVectors(accel, Eigen::Vector3d::UnitZ());
    accel_lp_ = q6_ * accel;
    gyro_lp_ = gyro;
    accel_sensor_lp_ = accel;
    started_ = true;
  } else {
    // The sample's rate over the period before it: a MEMS gyro's output is the rate averaged by
    // its low-pass filter (on BROAD this beats the mean of both ends, 2.34 against 2.42 deg).
    const Eigen::Vector3d rate = gyro - bias_;
    const double angle = rate.norm() * period_s;
    if (angle > 0.0) q6_ = (q6_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate / rate.norm()))).normalized();
  }
  correctInclination(accel, period_s);
  if (mag.allFinite() && mag.squaredNorm() > 0.0) correctHeading(mag, period_s);
  learnBias(gyro, accel, period_s);
}

void Ahrs::correctInclination(const Eigen::Vector3d& accel, double period_s) {
  accel_lp_ += gainFor(settings_.tau_acc_s, period_s) * (q6_ * accel - accel_lp_);
  const Eigen::Quaterniond level = Eigen::Quaterniond::FromTwoVectors(accel_lp_, Eigen::Vector3d::UnitZ());
  q6_ = (level * q6_).normalized();
  accel_lp_ = level * accel_lp_;
}

void Ahrs::correctHeading(const Eigen::Vector3d& mag, double period_s) {
  const Eigen::Vector3d m = q6_ * mag;  // z is up here, heading free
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
  if (disturbed_) return;
  field_norm_ += gainFor(60.0, period_s) * (norm - field_norm_);
  field_dip_ += gainFor(60.0, period_s) * (dip - field_dip_);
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

void Ahrs::learnBias(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double period_s) {
  const double k = gainFor(0.5, period_s);
  gyro_lp_ += k * (gyro - gyro_lp_);
  accel_sensor_lp_ += k * (accel - accel_sensor_lp_);
  const bool steady = (gyro - gyro_lp_).norm() < settings_.rest_gyro_radps &&
                      gyro_lp_.norm() < kMaxBias_radps &&
                      (accel - accel_sensor_lp_).norm() < settings_.rest_accel_mps2;
  rest_time_s_ = steady ? rest_time_s_ + period_s : 0.0;
  if (atRest()) bias_ += gainFor(settings_.tau_bias_s, period_s) * (gyro_lp_ - bias_);
}

}  // namespace flexnav
