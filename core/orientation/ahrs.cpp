#include "core/orientation/ahrs.h"

#include <algorithm>
#include <cmath>

#include "core/common/lowpass_gain.h"
#include "core/common/units.h"
#include "core/orientation/field_account.h"

namespace flexnav {

namespace {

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
    : settings_(settings), accel_lp_(settings.tau_acc_s), bias_filter_(settings.bias, settings.tau_acc_s),
      field_check_(settings.field_rotation) {}

Eigen::Quaterniond Ahrs::orientation() const {
  // The gyro's output lags the motion by its filter delay: turn on by the rate over that delay.
  return (aboutUp(heading_offset_) * q6_ * turnBy(rate_, settings_.gyro_delay_s)).normalized();
}

void Ahrs::startFrom(const Eigen::Quaterniond& sensor_to_enu, const Eigen::Vector3d& bias,
                     const Eigen::Matrix3d& bias_covariance) {
  gyro_q_ = sensor_to_enu.normalized();  // its heading stays in q6_: the field's offset from it is measured as ever
  start_given_ = true;
  bias_filter_.startFrom(bias, bias_covariance);
}

void Ahrs::update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag,
                  double period_s, bool uniform_field) {
  if (!started_) {
    if (start_given_) accel_lp_.startSettledOn(Eigen::Vector3d(0.0, 0.0, kStandardGravity_mps2), period_s);
    else gyro_q_ = levelling(accel);
    q6_ = gyro_q_;
    gyro_lp_ = gyro;
    accel_sensor_lp_ = accel;
    mag_sensor_lp_ = mag;
    started_ = true;
  } else {
    integrateGyro(gyro - bias_filter_.bias(), period_s);
  }
  const Eigen::Vector2d correction = correctInclination(accel, period_s);
  const Eigen::Vector3d live = liveField(mag, period_s);
  const bool with_field = live.squaredNorm() > 0.0;
  if (with_field) field_check_.update(rate_, live, period_s, biasSigma());  // field_rotation_check.h
  const bool world_field = field_check_.verdict() != FieldVerdict::kFollowsSensor;
  const Eigen::Vector3d field = with_field ? field_check_.usable(live) : live;  // less any offset found
  if (with_field && uniform_field) correctHeading(undelayedField(field, rate_), !world_field, period_s);
  else heading_paused_ = heading_started_;  // no field, or the chain withheld it
  // A field that does not turn with the world gives no heading, but the turns it still shows
  // (the Earth's part of it turns) keep a slow rotation from passing for rest. One that is not
  // uniform turns as the sensor moves through it: no help to the rest test.
  const Eigen::Vector3d rest_field = !uniform_field ? Eigen::Vector3d::Zero() : world_field ? field : live;
  detectRest(gyro, accel, rest_field, period_s);
  const RestRate rest{atRest(), rest_with_field_, atRest() ? restRate(period_s) : Eigen::Vector3d::Zero()};
  bias_filter_.update(q6_.toRotationMatrix(), correction / period_s, rest, motionAccelShare(accel, period_s), period_s);
}

// Zero where the reading is no field: missing, weaker than any Earth field, or a magnetometer
// that repeats one reading while the gyro turns faster than any bias can (noise-free data at
// rest repeats too, and is live; a turn of a degree moves a live one's reading by five LSBs).
Eigen::Vector3d Ahrs::liveField(const Eigen::Vector3d& mag, double period_s) {
  if (!mag.allFinite() || mag.norm() < kWeakestEarthField_uT) {
    field_use_ = FieldUse::kNone;
    return Eigen::Vector3d::Zero();
  }
  const bool same = mag == last_field_;
  same_field_s_ = same ? same_field_s_ + period_s : 0.0;
  same_field_turn_ = same ? same_field_turn_ + rate_.norm() * period_s : 0.0;  // rate_: the last sample's
  last_field_ = mag;
  const bool stuck = same_field_s_ >= kStuckField_s && same_field_turn_ > settings_.bias.max_bias_radps * same_field_s_;
  if (!stuck) return mag;  // correctHeading() tells what it did
  field_use_ = FieldUse::kDead;
  return Eigen::Vector3d::Zero();
}

void Ahrs::integrateGyro(const Eigen::Vector3d& rate, double period_s) {
  // The sample's rate over the period before it: a MEMS gyro's output is the rate averaged by
  // its low-pass filter (on BROAD this beats the mean of both ends, 2.34 against 2.42 deg).
  rate_ = rate;
  // The heading error a fast turn leaves fades with the heading filter's time constant: so does its rate here.
  peak_rate_ = std::max(rate.norm(), peak_rate_ + lowpassGain(settings_.tau_mag_s, period_s) * (rate.norm() - peak_rate_));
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

void Ahrs::correctHeading(const Eigen::Vector3d& mag, bool follows_sensor, double period_s) {
  const Eigen::Vector3d m = q6_ * mag;  // z is up here, heading free
  if (follows_sensor || fieldDisturbed(m, period_s)) {  // never a new normal from a field that is not the world's
    field_use_ = follows_sensor ? FieldUse::kFollowsSensor : FieldUse::kDisturbed;
    heading_paused_ = heading_started_;
    return;
  }
  field_use_ = field_check_.verdict() == FieldVerdict::kWorldOffset ? FieldUse::kWorldOffset : FieldUse::kWorld;
  // The field's horizontal part must point north (+y): the heading offset that makes it so.
  const double measured = std::atan2(m.x(), m.y());
  const double noise = headingNoise(period_s);
  if (!heading_started_) {
    heading_offset_ = measured;
    heading_started_ = true;
    bias_filter_.startHeading(noise);
  }
  // Converge fast at the start, then filter slowly.
  field_time_s_ += period_s;
  const double tau = field_time_s_ < 2.0 ? 0.2 : settings_.tau_mag_s;
  // After a pause the field may be another (a new normal, a magnet that passed for the world's):
  // what the heading drifted meanwhile is not the bias's.
  if (heading_paused_) bias_filter_.restartHeading(noise, lowpassGain(tau, period_s));
  heading_paused_ = false;
  const HeadingInnovation innovation{wrapAngle(measured - heading_offset_), noise, lowpassGain(tau, period_s),
                                     peak_rate_ < settings_.bias.sigma_motion_radps / settings_.bias.scale_error,
                                     rate_.norm() * period_s};
  heading_offset_ = wrapAngle(heading_offset_ + bias_filter_.correctHeading(innovation));
}

// The heading's error per sample as white noise: heading_error_deg correlated over heading_error_s.
double Ahrs::headingNoise(double period_s) const {
  const double sigma = settings_.heading_error_deg * kDegToRad;
  return 2.0 * sigma * sigma * settings_.heading_error_s / period_s;
}

// How far the bias-corrected rate may be off beyond what the field check's share allows for
// already (a bias known to VQF's accuracy in motion on each axis): the bias filter's uncertainty.
double Ahrs::biasSigma() const {
  const double sigma = std::sqrt(bias_filter_.covariance().trace());
  return std::max(0.0, sigma - std::sqrt(3.0) * settings_.bias.sigma_motion_radps);
}

// The share of VQF's noise in motion in this step's inclination correction: the accelerations
// that make that noise show in the accelerometer's magnitude, low-passed as the correction is.
// At the rest test's acceleration limit (between rest and motion) and above, the whole share;
// below, less, down to the accelerometer's own noise.
double Ahrs::motionAccelShare(const Eigen::Vector3d& accel, double period_s) {
  const double d2 = std::pow(accel.norm() - kStandardGravity_mps2, 2);
  motion_accel_var_ += (motion_accel_var_ < 0.0 ? 1.0 : lowpassGain(settings_.tau_acc_s, period_s)) * (d2 - motion_accel_var_);
  const double limit2 = settings_.rest_accel_mps2 * settings_.rest_accel_mps2;
  const double noise2 = settings_.accel_noise_density * settings_.accel_noise_density / period_s;
  return std::clamp(motion_accel_var_ / limit2, noise2 / limit2, 1.0);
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
  field_norm_ += lowpassGain(60.0, period_s) * (norm - field_norm_);
  field_dip_ += lowpassGain(60.0, period_s) * (dip - field_dip_);
  return false;
}

// The low-passes start from the first sample, with its full noise: they are settled after a few
// time constants. (A running mean at first instead was tried: docs/orientation.md.)
constexpr double kRestLowpass_s = 0.5;
constexpr double kLowpassSettled_s = 3.0 * kRestLowpass_s;
constexpr double kFieldNoise_s = 5.0;  // the field's noise is learnt over this long

void Ahrs::detectRest(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag,
                      double period_s) {
  const bool with_field = mag.squaredNorm() > 0.0;
  rest_lp_gain_ = lowpassGain(kRestLowpass_s, period_s);
  gyro_lp_ += rest_lp_gain_ * (gyro - gyro_lp_);
  accel_sensor_lp_ += rest_lp_gain_ * (accel - accel_sensor_lp_);
  mag_sensor_lp_ = with_field ? Eigen::Vector3d(mag_sensor_lp_ + rest_lp_gain_ * (mag - mag_sensor_lp_)) : Eigen::Vector3d::Zero();
  lp_time_s_ += period_s;
  const bool steady = lp_time_s_ >= kLowpassSettled_s && (gyro - gyro_lp_).norm() < settings_.rest_gyro_radps &&
                      gyro_lp_.norm() < settings_.bias.max_bias_radps &&  // a steady rate above it is a turn
                      (accel - accel_sensor_lp_).norm() < settings_.rest_accel_mps2;
  if (with_field && (steady || field_noise_samples_ == 0)) {  // while steady: motion would inflate it
    // A running mean at first, so the estimate is there from the first rest on.
    const double gain = std::max(1.0 / ++field_noise_samples_, lowpassGain(kFieldNoise_s, period_s));
    field_noise_var_ += gain * ((mag - mag_sensor_lp_).squaredNorm() / 3.0 - field_noise_var_);
  }
  if (steady && rest_time_s_ > 0.0 && with_field == rest_with_field_) rest_turn_ = turnSinceRestBegan(with_field);
  if (!steady || rest_time_s_ == 0.0 || with_field != rest_with_field_ || turnEndsRest(rest_turn_, with_field)) {
    beginRest(with_field);
    rest_time_s_ = steady ? period_s : 0.0;
    return;
  }
  rest_time_s_ += period_s;
  rest_gyro_sum_ += gyro_lp_;
  ++rest_samples_;
}

// The sensor's turn since the rest began as the fields see it: for unit directions v,
// dv = v x turn, solved in least squares for both fields (without a field, about the horizontal
// axes only).
Eigen::Vector3d Ahrs::turnSinceRestBegan(bool with_field) const {
  const Eigen::Vector3d a0 = rest_accel_dir_, a1 = accel_sensor_lp_.normalized();
  if (!with_field) return (a1 - a0).cross(a0);
  const Eigen::Vector3d m0 = rest_mag_dir_, m1 = mag_sensor_lp_.normalized();
  const Eigen::Matrix3d normal = 2.0 * Eigen::Matrix3d::Identity() - a0 * a0.transpose() - m0 * m0.transpose();
  return normal.inverse() * ((a1 - a0).cross(a0) + (m1 - m0).cross(m0));
}

// About the horizontal axes the accelerometer sees a turn to a few hundredths of a degree; about
// gravity only the field's horizontal part turns, so there the field's noise (two low-passed
// directions, over the sine of the angle between field and gravity) sets how slow a rotation can
// be told from rest: rest_field_sigmas of it, at least rest_turn_deg.
bool Ahrs::turnEndsRest(const Eigen::Vector3d& turn, bool with_field) const {
  const double limit = settings_.rest_turn_deg * kDegToRad;
  const double about_up = turn.dot(rest_accel_dir_);
  if ((turn - about_up * rest_accel_dir_).norm() > limit) return true;
  if (!with_field) return false;
  const double sin_field_up = std::max(0.1, rest_mag_dir_.cross(rest_accel_dir_).norm());
  const double direction_noise = std::sqrt(field_noise_var_ * 0.5 * rest_lp_gain_) / mag_sensor_lp_.norm();
  return std::abs(about_up) > std::max(limit, settings_.rest_field_sigmas * std::sqrt(2.0) * direction_noise / sin_field_up);
}

// The mean (low-passed) rate since the rest began less the turn the fields saw in that time:
// what a rotation too slow to end the rest would otherwise leave in the bias.
Eigen::Vector3d Ahrs::restRate(double period_s) const {
  const Eigen::Vector3d mean = rest_gyro_sum_ / rest_samples_;
  const double seconds = (rest_samples_ - 1) * period_s;
  return seconds > 0.0 ? Eigen::Vector3d(mean - rest_turn_ / seconds) : mean;
}

void Ahrs::beginRest(bool with_field) {
  rest_accel_dir_ = accel_sensor_lp_.normalized();
  rest_mag_dir_ = with_field ? mag_sensor_lp_.normalized() : Eigen::Vector3d::Zero();
  rest_with_field_ = with_field;
  rest_gyro_sum_ = gyro_lp_;
  rest_samples_ = 1;
  rest_turn_.setZero();
}

constexpr double kLonePeriod_s = 0.01;

std::vector<Eigen::Quaterniond> ahrsOrientations(const std::vector<ImuSample>& samples, const AhrsSettings& settings,
                                                 FieldAccount* field) {
  Ahrs ahrs(settings);
  return ahrsOrientations(ahrs, samples, field);
}

std::vector<Eigen::Quaterniond> ahrsOrientations(Ahrs& ahrs, const std::vector<ImuSample>& samples, FieldAccount* field) {
  std::vector<Eigen::Quaterniond> out;
  out.reserve(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const ImuSample& s = samples[i];
    // A lone sample has no period: the first update only levels, its gains barely depend on it.
    const double period_s = samples.size() < 2 ? kLonePeriod_s : samplePeriod_s(samples, i);
    ahrs.update(s.gyro_radps, s.accel_mps2, s.mag_uT, period_s);
    if (field) field->add(ahrs, s.gyro_radps, s.mag_uT, false, period_s);
    out.push_back(ahrs.orientation());
  }
  return out;
}

}  // namespace flexnav
