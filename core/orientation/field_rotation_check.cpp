#include "core/orientation/field_rotation_check.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/common/lowpass_gain.h"
#include "core/common/units.h"

namespace flexnav {

FieldRotationCheck::FieldRotationCheck(const FieldRotationSettings& settings) : settings_(settings) {}

void FieldRotationCheck::update(const Eigen::Vector3d& rate_radps, const Eigen::Vector3d& field_uT, double period_s,
                                double bias_sigma_radps) {
  if (!field_uT.allFinite()) return;
  bias_sigma_radps_ = bias_sigma_radps;
  const double angle = rate_radps.norm() * period_s;
  if (started_ && angle > 0.0)
    gyro_q_ = (gyro_q_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate_radps / rate_radps.norm()))).normalized();
  const double gain = started_ ? lowpassGain(settings_.lowpass_s, period_s) : 1.0;
  field_lp_ += gain * (gyro_q_ * field_uT - field_lp_);
  gyro_lp_ += gain * (gyro_q_.toRotationMatrix() - gyro_lp_);
  if (!started_) {
    started_ = true;
    startWindow();
    return;
  }
  window_s_ += period_s;
  // The turn since the window began is window_q_^-1 gyro_q_, whose w is the two's dot product.
  if (std::abs(window_q_.coeffs().dot(gyro_q_.coeffs())) <= std::cos(0.5 * settings_.min_turn_deg * kDegToRad)) {
    judgeWindow();
    startWindow();
  } else if (window_s_ > settings_.max_window_s) {
    startWindow();
  }
}

// Whether the field less `offset` stayed still in the gyro frame over the window, to within a
// share of the change a world field makes in the sensor frame over the same turn. A bias error
// turns the gyro frame, and a world field in it, by up to bias_sigma x window: the change across
// the field that such a turn explains is not held against it (in a slow turn it is a large share:
// 0.5 deg/s against 2 deg/s).
bool FieldRotationCheck::explains(const Eigen::Vector3d& offset) const {
  const Eigen::Vector3d world = window_field_ - window_gyro_ * offset;
  Eigen::Vector3d unexplained = (field_lp_ - gyro_lp_ * offset) - world;
  const Eigen::Vector3d along = unexplained.dot(world) / world.squaredNorm() * world;
  const Eigen::Vector3d across = unexplained - along;
  const double drift = bias_sigma_radps_ * window_s_ * world.norm();
  if (across.norm() > 0.0) unexplained = along + across * std::max(0.0, 1.0 - drift / across.norm());
  const Eigen::Vector3d predicted_change = gyro_q_.conjugate() * world - window_q_.conjugate() * world;
  return unexplained.norm() < settings_.max_unexplained * predicted_change.norm();
}

void FieldRotationCheck::judgeWindow() {
  if (explains(Eigen::Vector3d::Zero())) {
    failed_in_row_ = 0;
    // A turn about the offset's own direction looks like the world's: after a field that did
    // not, trust takes several such turns in a row.
    world_turns_ = verdict_ == FieldVerdict::kFollowsSensor || world_turns_ > 0 ? world_turns_ + 1 : settings_.turns_to_trust;
    if (world_turns_ < settings_.turns_to_trust) return;
    verdict_ = FieldVerdict::kWorld;
    normal_.setZero();
    rhs_.setZero();
    return;
  }
  world_turns_ = 0;
  if (!skipsChange()) addTurnToOffset();
}

// The first turn the field fails after one it passed holds the change itself (a magnet came or
// moved within it): neither the old field nor the new one, so it joins no estimate. A second in a
// row means the field did change: what was learnt of an old offset is dropped.
bool FieldRotationCheck::skipsChange() {
  if (verdict_ == FieldVerdict::kWorldOffset && explains(offset_)) {
    failed_in_row_ = 0;
    return false;
  }
  ++failed_in_row_;
  if (failed_in_row_ == 1 && verdict_ != FieldVerdict::kFollowsSensor) {
    change_from_offset_ = verdict_ == FieldVerdict::kWorldOffset;
    verdict_ = FieldVerdict::kFollowsSensor;
    return true;
  }
  if (failed_in_row_ == 2 && change_from_offset_) normal_.setZero(), rhs_.setZero();
  return false;
}

void FieldRotationCheck::addTurnToOffset() {
  const Eigen::Matrix3d m = gyro_lp_ - window_gyro_;
  normal_ = settings_.kept_per_turn * normal_ + m.transpose() * m;
  rhs_ = settings_.kept_per_turn * rhs_ + m.transpose() * (field_lp_ - window_field_);
  if (offsetKnown()) {
    offset_ = normal_.ldlt().solve(rhs_);
    if (explains(offset_)) {
      verdict_ = FieldVerdict::kWorldOffset;
      failed_in_row_ = 0;
      return;
    }
  }
  verdict_ = FieldVerdict::kFollowsSensor;
}

bool FieldRotationCheck::offsetKnown() const {
  // One turn by angle a about one axis gives 2 (1 - cos a) about the two axes across it, and
  // nothing about its own axis: the offset along an axis the sensor only turned about is unknown.
  const double one_turn = 2.0 * (1.0 - std::cos(settings_.min_turn_deg * kDegToRad));
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(normal_, Eigen::EigenvaluesOnly).eigenvalues();
  return eig(0) >= settings_.min_offset_turns * one_turn && eig(0) >= settings_.min_offset_span * eig(2);
}

void FieldRotationCheck::startWindow() {
  window_field_ = field_lp_;
  window_gyro_ = gyro_lp_;
  window_q_ = gyro_q_;
  window_s_ = 0.0;
}

}  // namespace flexnav
