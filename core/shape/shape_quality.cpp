#include "core/shape/shape_quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/common/lowpass_gain.h"
#include "core/common/units.h"

namespace flexnav {

namespace {

// The angle the innovation leaves beyond what motion explains (rad).
double excess_rad(double innovation_deg, double allowance_deg) {
  return std::max(0.0, innovation_deg - allowance_deg) * kDegToRad;
}

}  // namespace

std::string describeDoubts(unsigned doubts, const std::string& separator) {
  static const std::pair<unsigned, const char*> kPhrases[] = {
      {kDoubtGyroClipped, "a gyroscope at its range's end"},
      {kDoubtOrientationOff, "a sensor's orientation tilted off its gravity"},
      {kDoubtNoCradle, "no cradle reference (the instrument moved from the start)"},
      {kDoubtUncalibrated, "the accelerometers do not read g at rest (calibration missing or wrong)"},
      {kDoubtNotAssessed, "the method has no estimate of its own error"},
      {kDoubtLoopForming, "a loop forming (the live tip's lumen is moving)"},
  };
  std::string text;
  for (const auto& [bit, phrase] : kPhrases)
    if (doubts & bit) text += (text.empty() ? "" : separator) + std::string(phrase);
  return text;
}

ChainHealth::ChainHealth(size_t sensors, const ChainHealthSettings& settings) : settings_(settings), sensors_(sensors) {}

void ChainHealth::update(const std::vector<const ImuSample*>& samples, const std::vector<Eigen::Quaterniond>& sensor_to_enu,
                         const std::vector<bool>& field_rejected, double period_s) {
  const double gain = lowpassGain(settings_.innovation_tau_s, period_s);
  std::vector<double> norms;
  for (const ImuSample* s : samples) norms.push_back(s->mag_uT.norm());
  std::nth_element(norms.begin(), norms.begin() + norms.size() / 2, norms.end());
  const double median_uT = norms[norms.size() / 2];
  for (size_t i = 0; i < sensors_.size(); ++i) {
    // In the Earth's field every sensor reads the same magnitude: one that does not is near steel.
    const bool field_uniform = std::abs(samples[i]->mag_uT.norm() / median_uT - 1.0) < settings_.field_tolerance;
    updateSensor(sensors_[i], *samples[i], sensor_to_enu[i], !field_rejected[i] && field_uniform, gain, period_s);
    if (!started_) {
      rest_g_sum_ += samples[i]->accel_mps2.norm();
      ++rest_g_count_;
    }
  }
}

void ChainHealth::updateSensor(Sensor& sensor, const ImuSample& sample, const Eigen::Quaterniond& sensor_to_enu,
                               bool field_used, double gain, double period_s) {
  sensor.since_clip_s = sample.clipped ? 0.0 : sensor.since_clip_s + period_s;
  const Eigen::Vector3d up = sensor_to_enu * sample.accel_mps2;
  const Eigen::Vector3d field = sensor_to_enu * sample.mag_uT;
  const Eigen::Vector2d north = field.head<2>();
  const bool field_ok = field_used && north.allFinite() && north.squaredNorm() > 1e-6;
  if (!sensor.started) {
    if (up.allFinite() && up.squaredNorm() > 0.0) sensor.up_lp = up.normalized();
    if (field_ok) sensor.north_lp = north.normalized();
    sensor.started = true;
    return;
  }
  if (up.allFinite() && up.squaredNorm() > 0.0) sensor.up_lp = (sensor.up_lp + gain * (up.normalized() - sensor.up_lp)).normalized();
  if (field_ok) sensor.north_lp = (sensor.north_lp + gain * (north.normalized() - sensor.north_lp)).normalized();
}

void ChainHealth::startFrom(bool as_planned, bool rested) {
  started_ = true;
  start_doubts_ = as_planned ? 0u : kDoubtNoCradle;
  if (rest_g_count_ > 0 && rested &&
      std::abs(rest_g_sum_ / rest_g_count_ / kStandardGravity_mps2 - 1.0) > settings_.cradle_g_tolerance)
    start_doubts_ |= kDoubtUncalibrated;
}

double ChainHealth::tilt_deg(size_t sensor) const {
  return std::acos(std::clamp(sensors_[sensor].up_lp.z(), -1.0, 1.0)) * kRadToDeg;
}

double ChainHealth::innovation_deg(size_t sensor) const {
  const Eigen::Vector2d& north = sensors_[sensor].north_lp;
  return std::hypot(tilt_deg(sensor), std::abs(std::atan2(north.x(), north.y())) * kRadToDeg);
}

std::vector<double> ChainHealth::sensorSigmas_rad(double floor_rad) const {
  std::vector<double> sigmas(sensors_.size());
  for (size_t i = 0; i < sensors_.size(); ++i)
    sigmas[i] = std::hypot(floor_rad, excess_rad(innovation_deg(i), settings_.allowance_deg));
  return sigmas;
}

unsigned ChainHealth::doubts() const {
  unsigned doubts = start_doubts_;
  for (size_t i = 0; i < sensors_.size(); ++i) {
    if (sensors_[i].since_clip_s < settings_.clip_hold_s) doubts |= kDoubtGyroClipped;
    if (tilt_deg(i) > settings_.doubt_deg) doubts |= kDoubtOrientationOff;
  }
  return doubts;
}

ShapeQuality unassessedQuality() {
  return ShapeQuality{false, std::numeric_limits<double>::quiet_NaN(), kDoubtNotAssessed};
}

ShapeQuality assessShape(const ChainHealthSettings& settings, unsigned doubts, double tip_error_mm) {
  ShapeQuality q;
  q.doubts = doubts;
  q.tip_error_mm = tip_error_mm;
  q.trusted = doubts == 0 && tip_error_mm <= settings.trusted_tip_error_mm;
  return q;
}

}  // namespace flexnav
