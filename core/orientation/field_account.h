#pragma once
// One sensor's magnetometer over a run: how long its field gave the heading, and how long it did
// not and why (core/orientation/field_use.h), for the user to be told when a heading came from the
// gyro and accelerometer alone. Added up after each AHRS update, outside it.
//
// What the AHRS cannot say itself: why the chain withheld a field (ChainOrientation gives the AHRS
// none while the sensor's field differs from the rest of the chain's), and whether an axis is
// held at its range's end: it repeats one reading while the sensor turns, and that reading is
// stronger than any Earth field (the range itself is not known: a constant reading is all the
// data say).
#include <array>

#include <Eigen/Core>

#include "core/orientation/ahrs.h"

namespace flexnav {

class FieldAccount {
 public:
  explicit FieldAccount(const AhrsSettings& settings = {});

  /// One sample, after `ahrs` was updated with it: the raw rate and reading, and whether the chain
  /// withheld the reading from the AHRS.
  void add(const Ahrs& ahrs, const Eigen::Vector3d& gyro_radps, const Eigen::Vector3d& mag_uT, bool withheld,
           double period_s);

  double total_s() const { return total_s_; }
  double seconds(FieldUse use) const { return seconds_[static_cast<int>(use)]; }
  double withoutHeading_s() const;
  /// Of total_s (0 before any sample).
  double share(FieldUse use) const;
  double withoutHeadingShare() const;
  /// The no-heading use of the most seconds (kWorld when the field always gave the heading).
  FieldUse mainFault() const;
  /// The hard-iron offset last taken out (zero if none was).
  const Eigen::Vector3d& offset_uT() const { return offset_uT_; }

 private:
  FieldUse withheldUse(const Eigen::Vector3d& mag_uT) const;
  void followRepeats(const Eigen::Vector3d& turn_rate, const Eigen::Vector3d& mag_uT, double period_s);

  double turning_radps_;     // a turn faster than any gyro bias
  double telling_turn_rad_;  // a turn that moves a live field well beyond its noise
  std::array<double, kFieldUses> seconds_{};
  double total_s_ = 0.0;
  Eigen::Vector3d offset_uT_ = Eigen::Vector3d::Zero();
  // Per axis: the last reading, how long it has repeated and how far the sensor turned meanwhile.
  Eigen::Array3d last_ = Eigen::Array3d::Zero(), same_s_ = Eigen::Array3d::Zero(), same_turn_ = Eigen::Array3d::Zero();
  Eigen::Array<bool, 3, 1> held_ = Eigen::Array<bool, 3, 1>::Constant(false);
};

}  // namespace flexnav
