#pragma once
// MEMS sensor error model, per 3-axis sensor:
//   reading = quantise(saturate(M * truth + bias + bias_walk(t) + white_noise))
// with M = I + diag(scale error) + cross-axis terms. Defaults follow the TDK InvenSense
// ICM-20948 datasheet (DS-000189 rev 1.3, tables 1-3); values the datasheet does not give are
// marked "assumed" and chosen as typical for consumer MEMS.
#include <cstdint>
#include <random>

#include <Eigen/Core>

namespace flexnav {

struct TriadErrorSpec {
  double noise_density = 0.0;     // unit/sqrt(Hz); per-sample sigma = density * sqrt(rate)
  double bias_bound = 0.0;        // unit; initial bias drawn uniformly in +-bound per axis
  double bias_random_walk = 0.0;  // unit/sqrt(s)
  double scale_bound = 0.0;       // fraction; scale error uniform in +-bound
  double cross_axis_bound = 0.0;  // fraction; off-diagonal terms uniform in +-bound
  double full_scale = 0.0;        // unit; symmetric range, saturates beyond (0 = no limit)
  double lsb = 0.0;               // unit per count of the int16 output (0 = no quantisation)
};

struct MemsSpec {
  TriadErrorSpec accel;  // m/s^2
  TriadErrorSpec gyro;   // rad/s
  TriadErrorSpec mag;    // uT

  static MemsSpec icm20948();  // the default
  static MemsSpec ideal();     // no errors at all: for tests that check the kinematics
  static MemsSpec idealQuantised();  // no errors, but the ICM-20948's int16 LSBs and range (raw counts)
};

/// One sensor triad's drawn errors, and its evolving bias.
class TriadErrors {
 public:
  TriadErrors(const TriadErrorSpec& spec, std::mt19937_64& rng);
  /// Applies the model to a true value; advances the bias walk by one sample period.
  Eigen::Vector3d measure(const Eigen::Vector3d& truth, double rate_hz, std::mt19937_64& rng,
                          bool* saturated);

  const Eigen::Matrix3d& matrix() const { return matrix_; }
  const Eigen::Vector3d& initialBias() const { return initial_bias_; }
  const Eigen::Vector3d& bias() const { return bias_; }

 private:
  TriadErrorSpec spec_;
  Eigen::Matrix3d matrix_;
  Eigen::Vector3d initial_bias_;
  Eigen::Vector3d bias_;
};

}  // namespace flexnav
