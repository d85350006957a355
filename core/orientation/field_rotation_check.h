#pragma once
// Whether a sensor's magnetic field is the world's: the Earth's field, and a field bent by steel
// or a magnet that stays where it is, are fixed in the world, so as the sensor turns they turn the
// other way in its frame, by the rotation its gyro measures. A magnet fixed to the sensor (a
// magnetised part of the scope), a magnetometer that reads the same values whatever happens, or
// one held at its range's end do not: the reading stays put, or turns by less. Magnitude and dip
// tests cannot tell these apart from a new normal field; this test can, once the sensor has turned.
//
// The field is turned into the gyro frame (the sensor's frame at the start, turned on by the
// gyro alone) and low-passed there: a world field is still in that frame, so the low-pass adds no
// lag to it. Over each turn of at least `min_turn_deg` the filtered field's change (what a world
// field would not do) is compared with the change a world field makes in the sensor frame. Where
// the world model fails, the field may still be the world's plus an offset h fixed in the sensor
// frame (a hard-iron offset: the centre of the calibration's ellipsoid moved): in the gyro frame
// Q m = w + Q h, so each turn gives (Q1 - Q0) h = F1 - F0 (Q and F low-passed alike); h is their
// least squares, and the field less h is used again once it passes the test.
#include <Eigen/Geometry>

namespace flexnav {

struct FieldRotationSettings {
  // A turn this large changes a field at right angles to the axis by 17 % of its magnitude:
  // well above the magnetometer's noise (about 1 % of the Earth's field per sample, less low-passed).
  double min_turn_deg = 10.0;
  // The gyro's bias error (up to 0.3 deg/s after calibration) turns the prediction by 3 deg in
  // 10 s: longer windows without a large enough turn start again.
  double max_window_s = 10.0;
  // The world model holds when the change it does not explain is below this share of the change
  // it predicts (noise and bias leave about 10 %; a magnet as strong as the Earth's field, 100 %).
  double max_unexplained = 0.35;
  double lowpass_s = 0.5;  // the field's noise and the magnetometer's delay averaged out
  // The offset is trusted once the turns seen span every axis: the weakest direction of the normal
  // equations holds at least what one turn gives across its axis, and a tenth of the strongest
  // (turns about one axis only leave the offset along it unknown: an offset there looks like a
  // field fixed in the world).
  double min_offset_turns = 1.0;
  double min_offset_span = 0.1;
  // Each turn's share of the offset's estimate fades by this per later turn (halved after 35):
  // a magnet on the scope stays put for minutes, and is followed when it is moved.
  double kept_per_turn = 0.98;
  int turns_to_trust = 3;
};

enum class FieldVerdict {
  kUnknown,       // no turn large enough yet: the field is taken as it is
  kWorld,         // the field turns with the world
  kWorldOffset,   // the field less the estimated offset turns with the world
  kFollowsSensor  // neither: no heading from this field
};

class FieldRotationCheck {
 public:
  explicit FieldRotationCheck(const FieldRotationSettings& settings = {});

  /// One sample: the bias-corrected rate (rad/s) and the field (uT), `period_s` after the last;
  /// `bias_sigma_radps`: how far that rate's bias correction may be off.
  void update(const Eigen::Vector3d& rate_radps, const Eigen::Vector3d& field_uT, double period_s,
              double bias_sigma_radps = 0.0);

  FieldVerdict verdict() const { return verdict_; }
  /// The field to use: the reading less the offset when one is in use.
  Eigen::Vector3d usable(const Eigen::Vector3d& field_uT) const {
    return verdict_ == FieldVerdict::kWorldOffset ? Eigen::Vector3d(field_uT - offset_) : field_uT;
  }
  const Eigen::Vector3d& offset() const { return offset_; }

 private:
  void judgeWindow();
  bool skipsChange();
  void addTurnToOffset();
  void startWindow();
  bool explains(const Eigen::Vector3d& offset) const;
  bool offsetKnown() const;

  FieldRotationSettings settings_;
  FieldVerdict verdict_ = FieldVerdict::kUnknown;
  bool started_ = false;
  Eigen::Quaterniond gyro_q_ = Eigen::Quaterniond::Identity();  // sensor to the gyro frame
  Eigen::Vector3d field_lp_ = Eigen::Vector3d::Zero();           // the field in the gyro frame, low-passed
  Eigen::Matrix3d gyro_lp_ = Eigen::Matrix3d::Identity();        // gyro_q_ low-passed alike
  Eigen::Vector3d window_field_ = Eigen::Vector3d::Zero();       // both when the window began
  Eigen::Matrix3d window_gyro_ = Eigen::Matrix3d::Identity();
  Eigen::Quaterniond window_q_ = Eigen::Quaterniond::Identity();
  double window_s_ = 0.0;
  double bias_sigma_radps_ = 0.0;
  Eigen::Matrix3d normal_ = Eigen::Matrix3d::Zero();  // of the offset's least squares
  Eigen::Vector3d rhs_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  int world_turns_ = 0;    // turns in a row that the world explained, since one it did not
  int failed_in_row_ = 0;  // turns in a row that neither the world nor the offset in use explained
  bool change_from_offset_ = false;  // the field changed while an offset was in use
};

}  // namespace flexnav
