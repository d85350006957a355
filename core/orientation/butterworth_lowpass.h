#pragma once
// A second-order Butterworth low-pass for vectors, as VQF (Laidig & Seel 2022) filters the
// accelerometer: it passes the slow gravity direction like a first-order filter of the same time
// constant but damps the faster accelerations of motion by 40 dB a decade instead of 20.
// The time constant tau gives the cutoff sqrt(2) / (2 pi tau), VQF's convention.
#include <cmath>

#include <Eigen/Core>

namespace flexnav {

template <int N>
class ButterworthLowpass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  explicit ButterworthLowpass(double tau_s) : tau_s_(tau_s) {}

  /// Start settled on `x` (an input stepped `period_s` apart) instead of on the first input.
  void startSettledOn(const Vector& x, double period_s) {
    design(period_s);
    s1_ = (1.0 - b0_) * x;
    s2_ = (b2_ - a2_) * x;
    started_ = true;
  }

  /// Start from rest at zero instead of settled on the first input.
  void startAtZero() { started_ = true; }

  /// The filtered value after input `x`, taken `period_s` after the previous one. The first
  /// input starts the filter settled on it.
  Vector filter(const Vector& x, double period_s) {
    if (period_s != period_s_) design(period_s);
    if (!started_) {
      s1_ = (1.0 - b0_) * x;
      s2_ = (b2_ - a2_) * x;
      started_ = true;
    }
    // Direct form II transposed.
    const Vector y = b0_ * x + s1_;
    s1_ = b1_ * x - a1_ * y + s2_;
    s2_ = b2_ * x - a2_ * y;
    return y;
  }

 private:
  void design(double period_s) {  // bilinear transform with pre-warping
    period_s_ = period_s;
    const double cutoff_hz = std::sqrt(2.0) / (2.0 * M_PI * tau_s_);
    const double c = std::tan(M_PI * cutoff_hz * period_s);
    const double d = c * c + std::sqrt(2.0) * c + 1.0;
    b0_ = c * c / d;
    b1_ = 2.0 * b0_;
    b2_ = b0_;
    a1_ = 2.0 * (c * c - 1.0) / d;
    a2_ = (1.0 - std::sqrt(2.0) * c + c * c) / d;
  }

  double tau_s_;
  double period_s_ = 0.0;
  double b0_ = 0, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  Vector s1_ = Vector::Zero(), s2_ = Vector::Zero();
  bool started_ = false;
};

}  // namespace flexnav
