#pragma once
// The AHRS's gyro bias estimate: a Kalman filter on the three bias components, after the idea of
// VQF (Laidig & Seel 2022), written for FlexNav.
//  - at rest the low-passed rate is the bias, measured directly;
//  - in motion the inclination correction measures it: a bias error makes the gyro integration
//    turn the level frame at R * bias_error (R: sensor to level frame), which the accelerometer
//    correction then undoes. The correction's rate about the two horizontal axes, seen through
//    the same low-pass as the accelerometer, thus measures the low-passed R times the bias error,
//    noisily (it mostly carries motion accelerations). The large measurement noise and the slowly
//    growing covariance keep that learning slow, so motion accelerations average out;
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

struct GyroBiasSettings {
  // VQF's defaults (Laidig & Seel 2022), in rad/s: 0.5, 0.1 and 0.03 deg/s, 100 s, 2 deg/s.
  double sigma_init_radps = 0.0087;      // prior uncertainty
  double sigma_motion_radps = 0.00175;   // steady-state std in motion
  double sigma_rest_radps = 0.000524;    // steady-state std at rest
  double forgetting_s = 100.0;           // the time in which the std grows by 0.1 deg/s
  double max_step_error_radps = 0.035;   // one step's disagreement is clipped to this
  double max_bias_radps = 0.1;           // no MEMS gyro has more bias (the AHRS's rest limit)
};

class GyroBiasFilter {
 public:
  /// `tau_acc_s`: the accelerometer low-pass's time constant in the AHRS.
  GyroBiasFilter(const GyroBiasSettings& settings, double tau_acc_s);

  /// One step: `sensor_to_level` is the current rotation to the level (heading-free) frame,
  /// `correction_radps` the inclination correction's rate in that frame (x, y), `rest` the rest
  /// detection's verdict and mean rate: at rest that rate is the bias, about every axis when the
  /// field was steady too, else about the horizontal axes only.
  void update(const Eigen::Matrix3d& sensor_to_level, const Eigen::Vector2d& correction_radps, const RestRate& rest,
              double period_s);

  const Eigen::Vector3d& bias() const { return bias_; }
  const Eigen::Matrix3d& covariance() const { return p_; }

 private:
  double processNoise(double period_s) const;
  double measurementNoise(double steady_sigma, double period_s) const;
  void grow(double period_s);
  template <int Rows>
  void correct(const Eigen::Matrix<double, Rows, 3>& h, Eigen::Matrix<double, Rows, 1> error, double noise);

  GyroBiasSettings settings_;
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_;
  ButterworthLowpass<8> r_lp_;  // the horizontal rows of R (row by row) and R * bias, low-passed
};

}  // namespace flexnav
