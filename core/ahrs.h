#pragma once
// FlexNav's AHRS: gyroscope, accelerometer and magnetometer fused into the sensor-to-ENU
// orientation, in the manner of VQF (Laidig & Seel 2022), written for FlexNav:
//  - strapdown integration of the bias-corrected gyro rate (exact for a rate held over the period);
//  - inclination: the accelerometer rotated into the earth frame and low-pass filtered there
//    (tau_acc), so that the accelerations of motion average out, then the orientation is turned
//    so the filtered vector points up;
//  - heading: the offset between the gyro/accelerometer frame and north, from the horizontal
//    field, low-pass filtered (tau_mag), and frozen while the field's magnitude or dip differ
//    from the learnt reference (a magnet nearby); a field that stays different for
//    `new_field_s` is taken as the new normal;
//  - gyro bias: learnt while the sensor rests (rate and acceleration steady for rest_s).
#include <Eigen/Geometry>

namespace flexnav {

struct AhrsSettings {
  double tau_acc_s = 5.0;   // VQF uses 3 s and 9 s; on the 9 BROAD trials 5 s and 15 s do best
  double tau_mag_s = 15.0;
  double tau_bias_s = 1.0;           // bias filter while at rest
  double rest_s = 1.0;               // steady this long counts as rest
  double rest_gyro_radps = 0.035;    // 2 deg/s deviation from the rate's low-pass
  double rest_accel_mps2 = 0.5;
  double field_tolerance = 0.1;      // relative magnitude change that marks a disturbance
  double dip_tolerance_deg = 10.0;
  double new_field_s = 20.0;
};

class Ahrs {
 public:
  explicit Ahrs(const AhrsSettings& settings = {});

  /// One 9-axis sample (rad/s, m/s^2, uT) taken `period_s` after the previous one.
  void update(const Eigen::Vector3d& gyro_radps, const Eigen::Vector3d& accel_mps2, const Eigen::Vector3d& mag_uT,
              double period_s);

  /// Sensor to ENU.
  Eigen::Quaterniond orientation() const;
  const Eigen::Vector3d& gyroBias() const { return bias_; }
  bool magneticDisturbance() const { return disturbed_; }
  bool atRest() const { return rest_time_s_ >= settings_.rest_s; }

 private:
  void correctInclination(const Eigen::Vector3d& accel, double period_s);
  void correctHeading(const Eigen::Vector3d& mag, double period_s);
  void learnBias(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, double period_s);

  AhrsSettings settings_;
  bool started_ = false;
  Eigen::Quaterniond q6_ = Eigen::Quaterniond::Identity();  // sensor to a frame with z up, heading free
  Eigen::Vector3d accel_lp_ = Eigen::Vector3d::Zero();       // in that frame
  double heading_offset_ = 0.0;                              // rad, that frame to ENU about z
  bool heading_started_ = false;
  double field_time_s_ = 0.0;                                // time with an accepted field so far
  Eigen::Vector3d bias_ = Eigen::Vector3d::Zero();
  // Rest detection: low-passed rate and acceleration in the sensor frame.
  Eigen::Vector3d gyro_lp_ = Eigen::Vector3d::Zero(), accel_sensor_lp_ = Eigen::Vector3d::Zero();
  double rest_time_s_ = 0.0;
  // Magnetic reference and disturbance state.
  double field_norm_ = 0.0, field_dip_ = 0.0;
  bool disturbed_ = false;
  double disturbed_time_s_ = 0.0;
};

}  // namespace flexnav
