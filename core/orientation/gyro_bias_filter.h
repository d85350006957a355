#pragma once
// The AHRS's gyro bias estimate: a Kalman filter on the three bias components and the heading
// offset's error, after the idea of VQF (Laidig & Seel 2022), written for FlexNav.
//  - at rest the low-passed rate is the bias, measured directly;
//  - in motion the inclination correction measures it: a bias error makes the gyro integration
//    turn the level frame at R * bias_error (R: sensor to level frame), which the accelerometer
//    correction then undoes. The correction's rate about the two horizontal axes, seen through
//    the same low-pass as the accelerometer, thus measures the low-passed R times the bias error,
//    noisily: it carries the motion's accelerations, so its noise is VQF's in motion, less
//    where the accelerometer shows no acceleration (motion_share);
//  - about up the same drift turns the heading: the heading offset's error is a state, grown
//    each step by the drift a bias error makes, and the field's heading measures it. The heading
//    offset thus follows the field with the AHRS's low-pass gain once the bias is known, and the
//    bias about up is learnt without the heading trailing by bias x tau_mag (a second-order
//    loop). Only in slow motion: faster, the gyro's scale error drifts the heading more than the
//    bias does, and the heading's uncertainty grows by it instead;
//  - the covariance grows by a small process noise each step (the bias wanders with
//    temperature), up to its initial value.
#include <Eigen/Core>

#include "core/orientation/butterworth_lowpass.h"

namespace flexnav {

/// What the AHRS's rest detection says this step.
struct RestRate {
  bool at_rest = false;
  bool with_field = true;  // the field's direction was steady too, so no rotation about gravity hid in it
  Eigen::Vector3d mean_radps = Eigen::Vector3d::Zero();  // the mean rate since the rest began
};

/// The field's heading against the heading offset in use, one step.
struct HeadingInnovation {
  double innovation_rad = 0.0;  // the field's heading less the offset
  double noise_rad2 = 0.0;      // its variance per sample
  double steady_gain = 0.0;     // the offset's gain once the bias is known (the AHRS's heading low-pass)
  bool slow_motion = true;      // the bias may learn from it
  double turn_rad = 0.0;        // the sensor's turn this step
};

struct GyroBiasSettings {
  // VQF's defaults (Laidig & Seel 2022), in rad/s: 0.5, 0.1 and 0.03 deg/s, 100 s, 2 deg/s.
  double sigma_init_radps = 0.0087;      // prior uncertainty
  double sigma_motion_radps = 0.00175;   // steady-state std in motion
  double sigma_rest_radps = 0.000524;    // steady-state std at rest
  double forgetting_s = 100.0;           // the time in which the std grows by 0.1 deg/s
  double max_step_error_radps = 0.035;   // one step's disagreement is clipped to this
  double max_bias_radps = 0.1;           // no MEMS gyro has more bias (the AHRS's rest limit)
  // The gyro's scale error (ICM-20948, DS-000189 table 1: sensitivity +-1.5 %): the drift it
  // makes grows with the rate and is no bias. Above sigma_motion / scale_error (6.7 deg/s) it
  // exceeds the bias's accuracy in motion, so there the heading teaches the bias nothing.
  double scale_error = 0.015;
};

class GyroBiasFilter {
 public:
  /// `tau_acc_s`: the accelerometer low-pass's time constant in the AHRS.
  GyroBiasFilter(const GyroBiasSettings& settings, double tau_acc_s);

  /// One step: `sensor_to_level` is the current rotation to the level (heading-free) frame,
  /// `correction_radps` the inclination correction's rate in that frame (x, y), `rest` the rest
  /// detection's verdict and mean rate: at rest that rate is the bias, about every axis when the
  /// field was steady too, else about the horizontal axes only. `motion_share` (0..1] scales the
  /// correction's noise in motion.
  void update(const Eigen::Matrix3d& sensor_to_level, const Eigen::Vector2d& correction_radps, const RestRate& rest,
              double motion_share, double period_s);

  /// The field's heading this step: returns the heading offset's correction (rad).
  double correctHeading(const HeadingInnovation& heading);
  /// The heading offset was just set from one measurement of variance `noise_rad2`.
  void startHeading(double noise_rad2);
  /// The heading offset's error no longer tied to the bias, its variance the steady state's of
  /// `steady_gain`: the field comes back after a pause.
  void restartHeading(double noise_rad2, double steady_gain);

  /// Start from a bias known this well (another run's end, as the replay smoother's backward run).
  void startFrom(const Eigen::Vector3d& bias, const Eigen::Matrix3d& covariance);
  const Eigen::Vector3d& bias() const { return bias_; }
  Eigen::Matrix3d covariance() const { return p_.topLeftCorner<3, 3>(); }

 private:
  double processNoise(double period_s) const;
  double measurementNoise(double steady_sigma, double period_s) const;
  void predict(const Eigen::Vector3d& up_in_sensor, double period_s);
  void grow(double period_s);
  template <int Rows>
  void correct(const Eigen::Matrix<double, Rows, 3>& h, Eigen::Matrix<double, Rows, 1> error, double noise);
  void addToBias(const Eigen::Vector3d& step);

  GyroBiasSettings settings_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix4d p_ = Eigen::Matrix4d::Zero();  // of the bias (0-2) and the heading offset (3)
  ButterworthLowpass<8> r_lp_;  // the horizontal rows of R (row by row) and R * bias, low-passed
};

}  // namespace flexnav
