#pragma once
// FlexNav's AHRS: gyroscope, accelerometer and magnetometer fused into the sensor-to-ENU
// orientation, in the manner of VQF (Laidig & Seel 2022), written for FlexNav:
//  - strapdown integration of the bias-corrected gyro rate (exact for a rate held over the period)
//    into the "gyro frame", which no correction turns;
//  - inclination: the accelerometer rotated into the gyro frame and low-pass filtered there with a
//    second-order Butterworth filter (tau_acc), so that the accelerations of motion average out;
//    the level frame is the gyro frame turned so that the filtered vector points up;
//  - heading: the offset between the level frame and north, from the horizontal field, low-pass
//    filtered (tau_mag), and frozen while the field's magnitude or dip differ from the learnt
//    reference (a magnet nearby); a field that stays different for `new_field_s` is taken as the
//    new normal, unless it does not turn with the world as the gyro says the sensor turns (a
//    magnet on the sensor, a dead magnetometer: field_rotation_check.h), which gives no heading;
//  - gyro bias: a Kalman filter (gyro_bias_filter.h) fed by the mean rate at rest and, in
//    motion, by the inclination corrections. Rest is rate and acceleration steady for rest_s
//    *and* no turn of the sensor seen by the accelerometer and the magnetometer since the rest
//    began: a steady slow rotation is steady too, and learnt as bias it would be taken out of
//    every later rate (VQF's rest detection checks the rate and acceleration only; Laidig & Seel
//    2023). The turn the fields saw is also taken out of the rest's mean rate. Rotation about
//    gravity turns only the field, so without a field the rest learns the bias about the
//    horizontal axes only;
//  - sensor delays: the orientation is turned on by the rate over the gyro's delay, and the field
//    can be turned back by the rate over the magnetometer's delay (both measured on BROAD).
#include <vector>

#include <Eigen/Geometry>

#include "core/common/samples.h"
#include "core/common/units.h"

#include "core/orientation/butterworth_lowpass.h"
#include "core/orientation/field_rotation_check.h"
#include "core/orientation/field_use.h"
#include "core/orientation/gyro_bias_filter.h"

namespace flexnav {

// Each constant has its physical or published reason beside it, or was chosen leave-one-trial-out
// on the 9 BROAD trials with the simulated cases for choosing (ahrs_candidates.h; `flexnav
// eval-orientation --batch DIR --loto --with-sim`; docs/orientation.md): "LOTO: k of 9" is how
// many folds, each choosing on the other 8 trials, kept the value.
struct AhrsSettings {
  // VQF's 3 s (Laidig & Seel 2022). The second-order filter at 3 s against the first-order one at
  // its best 5 s, on the 9 BROAD trials: inclination 0.57 against 0.99 deg, total 1.99 against
  // 2.23 deg (grid 2..9 s: 3 s and 4 s do equally well, 1.99 and 1.98).
  double tau_acc_s = 3.0;
  // LOTO (9, 15, 25 s, with the bias learnt in motion): 25 s in 9 of 9 folds; LOTO mean 1.74 deg
  // on the nine, in sample 1.76 (15 s: 1.86), and the held-out simulated cases 0.65 against 0.68.
  // VQF uses 9 s (BROAD 2.17 deg before the motion bias).
  double tau_mag_s = 25.0;
  // Steady this long counts as rest. LOTO (1, 1.5 s) prefers 1.5 s (9 of 9 folds, 1.74 against
  // 1.76 deg), but the rest test's low-passes settle for 1.5 s first, so the first rest would
  // count only from 3 s, the end of a default cradle (core/shape): kept at 1 s.
  double rest_s = 1.0;
  // VQF's restThGyr (2 deg/s deviation from the rate's low-pass) and restThAcc.
  double rest_gyro_radps = 0.035;
  double rest_accel_mps2 = 0.5;
  // A rest ends when the fields have turned more than this since it began: what the largest
  // bias a calibration leaves (0.3 deg/s) turns in rest_s, so a rotation as fast as any bias ends
  // the rest before it counts (a slower one is taken out of the rest's mean rate); over 20 times
  // the accelerometer's low-passed direction noise (ICM-20948: 0.013 deg).
  double rest_turn_deg = 0.3;
  // About gravity: this many standard deviations of the field direction's noise, if that is
  // more: noise alone ends a rest about once in 2 million samples (two-sided). (Both limits were
  // first chosen on the slow-rotation suite and five BROAD trials; the simulator is flat over
  // 0.2-0.5 deg and 3-8 sigmas, and choosing them on BROAD does not carry over: LOTO 2.05 deg
  // with them in the grid.)
  double rest_field_sigmas = 5.0;
  // VQF's magNormTh, magDipTh and magNewTime: relative magnitude change and dip change that mark a
  // disturbance, and how long a changed field lasts before it is the new normal.
  double field_tolerance = 0.1;
  double dip_tolerance_deg = 10.0;
  double new_field_s = 20.0;
  // The myon aktos-t of BROAD: its gyro lags the optical reference by 0.72 samples (2.5 ms) on
  // all 9 trials (rate cross-correlation), its magnetometer lags the gyro by 3.6 samples (12.6 ms).
  // Set these to your IMU's filter delays.
  double gyro_delay_s = 0.0025;
  // LOTO (0, 12.6 ms): 0 in 9 of 9. Compensating the measured 12.6 ms takes out a field heading
  // error of up to 8 deg in fast turns, but that error had been cancelling the gyro's heading
  // drift in such turns (about 0.1 deg/s): BROAD trials 21 and 28 get worse, the mean 1.95 against
  // 1.89 deg.
  double mag_delay_s = 0.0;
  // The field's heading error that the gyro's drift about up must stand out from, for the bias
  // (gyro_bias_filter.h): about 1 deg (a calibrated magnetometer indoors: the room's steel, what
  // the calibration left), changing within about a second as the sensor turns or moves.
  double heading_error_deg = 1.0;
  double heading_error_s = 1.0;
  // The accelerometer's noise density, m/s^2/sqrt(Hz) (ICM-20948, DS-000189 table 2: 230 ug/sqrt(Hz)).
  double accel_noise_density = 230e-6 * kStandardGravity_mps2;
  GyroBiasSettings bias;
  FieldRotationSettings field_rotation;
};

class Ahrs {
 public:
  explicit Ahrs(const AhrsSettings& settings = {});

  /// One 9-axis sample (rad/s, m/s^2, uT) taken `period_s` after the previous one.
  /// `uniform_field` false: the field here is not the Earth's alone (a magnet near part of a chain
  /// of sensors, as the chain tells): no heading from it and no rest test with it, but the field
  /// check still follows it, so that its turns are judged without gaps.
  void update(const Eigen::Vector3d& gyro_radps, const Eigen::Vector3d& accel_mps2, const Eigen::Vector3d& mag_uT,
              double period_s, bool uniform_field = true);

  /// Sensor to ENU.
  Eigen::Quaterniond orientation() const;
  const Eigen::Vector3d& gyroBias() const { return bias_filter_.bias(); }
  Eigen::Matrix3d gyroBiasCovariance() const { return bias_filter_.covariance(); }
  /// Before the first update: start at `sensor_to_enu`, inclination settled there, and from a gyro
  /// bias known this well (rad/s, (rad/s)^2), as another run ended (the replay smoother's backward run).
  void startFrom(const Eigen::Quaterniond& sensor_to_enu, const Eigen::Vector3d& bias, const Eigen::Matrix3d& bias_covariance);
  bool magneticDisturbance() const { return disturbed_; }
  /// Whether this sample's field turned with the world (field_rotation_check.h), and the offset in use.
  FieldVerdict fieldVerdict() const { return field_check_.verdict(); }
  const Eigen::Vector3d& fieldOffset() const { return field_check_.offset(); }
  /// What this sample's reading did for the heading (core/orientation/field_account.h adds them up).
  FieldUse fieldUse() const { return field_use_; }
  bool atRest() const { return rest_time_s_ >= settings_.rest_s; }

 private:
  Eigen::Vector3d liveField(const Eigen::Vector3d& mag, double period_s);
  void integrateGyro(const Eigen::Vector3d& rate, double period_s);
  Eigen::Vector2d correctInclination(const Eigen::Vector3d& accel, double period_s);
  Eigen::Vector3d undelayedField(const Eigen::Vector3d& mag, const Eigen::Vector3d& rate) const;
  void correctHeading(const Eigen::Vector3d& mag, bool follows_sensor, double period_s);
  double biasSigma() const;
  double motionAccelShare(const Eigen::Vector3d& accel, double period_s);
  double headingNoise(double period_s) const;
  bool fieldDisturbed(const Eigen::Vector3d& level_field, double period_s);
  void detectRest(const Eigen::Vector3d& gyro, const Eigen::Vector3d& accel, const Eigen::Vector3d& mag,
                  double period_s);
  bool turnEndsRest(const Eigen::Vector3d& turn, bool with_field) const;
  void beginRest(bool with_field);
  Eigen::Vector3d restRate(double period_s) const;
  Eigen::Vector3d turnSinceRestBegan(bool with_field) const;

  AhrsSettings settings_;
  bool started_ = false;
  bool start_given_ = false;  // startFrom() set the orientation
  Eigen::Quaterniond gyro_q_ = Eigen::Quaterniond::Identity();   // sensor to the gyro frame
  Eigen::Quaterniond level_q_ = Eigen::Quaterniond::Identity();  // gyro frame to the level frame
  Eigen::Quaterniond q6_ = Eigen::Quaterniond::Identity();       // sensor to the level frame: z up, heading free
  ButterworthLowpass<3> accel_lp_;                               // the accelerometer in the gyro frame
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero();               // the last bias-corrected rate
  double heading_offset_ = 0.0;                                  // rad, level frame to ENU about z
  bool heading_started_ = false;
  bool heading_paused_ = false;  // the field gave no heading last time
  double peak_rate_ = 0.0;          // rad/s, the rate's peak, fading
  double motion_accel_var_ = -1.0;  // (m/s^2)^2, the accelerometer magnitude's low-passed deviation from g; < 0: none yet
  double field_time_s_ = 0.0;                                    // time with an accepted field so far
  GyroBiasFilter bias_filter_;
  FieldRotationCheck field_check_;
  Eigen::Vector3d last_field_ = Eigen::Vector3d::Zero();
  double same_field_s_ = 0.0;     // how long the magnetometer has read exactly last_field_
  double same_field_turn_ = 0.0;  // rad the sensor turned in that time
  // Rest detection: low-passed rate, acceleration and field in the sensor frame; the directions
  // when the rest began, and the mean rate since.
  Eigen::Vector3d gyro_lp_ = Eigen::Vector3d::Zero(), accel_sensor_lp_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_sensor_lp_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_accel_dir_ = Eigen::Vector3d::Zero(), rest_mag_dir_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_gyro_sum_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rest_turn_ = Eigen::Vector3d::Zero();  // since the rest began, as the fields saw it
  int rest_samples_ = 0;
  bool rest_with_field_ = false;
  double lp_time_s_ = 0.0;
  double field_noise_var_ = 0.0;  // uT^2 per axis, learnt while steady
  long field_noise_samples_ = 0;
  double rest_lp_gain_ = 0.0;     // of the rest low-passes, this step
  double rest_time_s_ = 0.0;
  // Magnetic reference and disturbance state.
  double field_norm_ = 0.0, field_dip_ = 0.0;
  bool disturbed_ = false;
  double disturbed_time_s_ = 0.0;
  FieldUse field_use_ = FieldUse::kNone;
};

class FieldAccount;

/// One sensor's series through one AHRS: the orientation after each sample, each period from the
/// sample times (samplePeriod_s). `field`: also add up what each sample's field did (field_account.h).
std::vector<Eigen::Quaterniond> ahrsOrientations(const std::vector<ImuSample>& samples, const AhrsSettings& settings = {},
                                                 FieldAccount* field = nullptr);
/// The same through a given AHRS, which keeps its state after the last sample.
std::vector<Eigen::Quaterniond> ahrsOrientations(Ahrs& ahrs, const std::vector<ImuSample>& samples, FieldAccount* field = nullptr);

}  // namespace flexnav
