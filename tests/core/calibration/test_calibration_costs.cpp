// Every Ceres cost of the calibration (the ellipsoid fit's two norm residuals, the magnetometer
// alignment's dip residual, the gyroscope alignment's turn residual) against numeric derivatives,
// with Ceres' GradientChecker, at points a calibration meets: where the solve starts (the
// identity, no rotation) and where it ends (a sensor's offsets, gains and misalignments).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration_residuals.h"
#include "core/calibration/turn_residual.h"
#include "core/common/units.h"
#include "tests/ceres_gradient_check.h"

using namespace flexnav;
using flexnav::testing::expectJacobiansMatchNumeric;

namespace {

struct NormPoint {
  const char* what;
  Eigen::Vector3d raw;
  double reference_norm;
  double offset[3], matrix[6];  // matrix: (m00, m11, m22, m01, m02, m12); its diagonal is the paper's gains
};

std::vector<NormPoint> normPoints() {
  return {{"accelerometer (m/s^2), near the identity", {0.3, -9.5, 1.7}, 9.81, {0.1, -0.2, 0.05}, {1.02, 0.98, 1.01, 0.01, -0.02, 0.015}},
          {"accelerometer at the solve's start", {-6.8, 4.1, 5.9}, 9.81, {0, 0, 0}, {1, 1, 1, 0, 0, 0}},
          {"magnetometer (uT), hard and soft iron", {35.2, -12.4, 41.0}, 48.0, {12.5, -20.3, 7.8}, {1.08, 0.93, 1.02, 0.04, -0.03, 0.02}}};
}

// A turn of `angle_deg` about `axis` in `seconds` (a smooth rate, seeded noise on it), sampled
// at 100 Hz by a gyroscope whose matrix is `truth`: its holds' directions after agree with that
// matrix but for the holds' own noise (about 0.1 deg).
TurnResidual turnAbout(const Eigen::Vector3d& axis, double angle_deg, double seconds, const Eigen::Matrix3d& truth,
                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.005);  // rad/s
  const int n = static_cast<int>(seconds * 100.0);
  const double peak_radps = angle_deg * kDegToRad * kPi / (2.0 * seconds);  // sin-shaped, integrating to the angle
  TurnResidual turn{{}, {}, Eigen::Vector3d(0.1, -0.2, 0.97).normalized(), Eigen::Vector3d(0.35, 0.2, -0.9).normalized(), {}, {}};
  Eigen::Quaterniond turned = Eigen::Quaterniond::Identity();  // body at the start <- body now
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector3d true_rate = axis.normalized() * peak_radps * std::sin(kPi * (j + 0.5) / n);
    const Eigen::Vector3d measured = truth.inverse() * true_rate + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    turn.rates.push_back(measured);
    turn.periods_s.push_back(0.01);
    const Eigen::Vector3d step = truth * measured * 0.01;
    turned = turned * Eigen::Quaterniond(Eigen::AngleAxisd(step.norm(), step.normalized()));
  }
  std::normal_distribution<double> hold_noise(0.0, 0.06 * kDegToRad);
  const auto held = [&](const Eigen::Vector3d& v) {
    const Eigen::Vector3d tilt(hold_noise(rng), hold_noise(rng), hold_noise(rng));
    return Eigen::AngleAxisd(tilt.norm(), tilt.normalized()) * v;
  };
  turn.up_after = held(turned.inverse() * turn.up_before);
  turn.field_after = held(turned.inverse() * turn.field_before);
  return turn;
}

// A gyroscope's matrix as the alignment finds one: 1 deg off the accelerometer's axes, gains
// 2 % apart.
Eigen::Matrix3d misalignedGyroscope() {
  return Eigen::AngleAxisd(1.0 * kDegToRad, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix() *
         Eigen::Vector3d(1.02, 0.99, 1.005).asDiagonal();
}

}  // namespace

TEST(TriadCalibration, CeresCostsMatchNumericDerivatives) {
  for (NormPoint p : normPoints()) {
    SCOPED_TRACE(p.what);
    double gains[3] = {p.matrix[0], p.matrix[1], p.matrix[2]};
    std::unique_ptr<ceres::CostFunction> full(NormResidualFull::create(p.raw, p.reference_norm));
    std::unique_ptr<ceres::CostFunction> paper(NormResidualPaper::create(p.raw, p.reference_norm));
    expectJacobiansMatchNumeric(*full, {p.offset, p.matrix});
    expectJacobiansMatchNumeric(*paper, {p.offset, gains});
  }
}

TEST(MagAlignment, CeresCostMatchesNumericDerivatives) {
  struct Point {
    const char* what;
    Eigen::Vector3d f, m;
    double angle_axis[3], dip_rad;
  };
  const std::vector<Point> points = {
      {"tilted, 1.5 deg misaligned, dip 65 deg", {0.1, -0.2, 0.97}, {0.35, 0.2, -0.9}, {0.01, -0.02, 0.015}, 1.13},
      {"at the solve's start: no rotation", {0.0, 0.0, 1.0}, {0.42, 0.0, -0.91}, {0.0, 0.0, 0.0}, 1.13},
      {"on its side, 3 deg misaligned, dip 71 deg", {0.98, 0.05, -0.19}, {-0.94, 0.3, 0.16}, {-0.03, 0.035, 0.02}, 1.24}};
  for (Point p : points) {
    SCOPED_TRACE(p.what);
    std::unique_ptr<ceres::CostFunction> cost(DipResidual::create(p.f.normalized(), p.m.normalized()));
    expectJacobiansMatchNumeric(*cost, {p.angle_axis, &p.dip_rad});
  }
}

TEST(GyroAlignment, CeresCostMatchesNumericDerivatives) {
  const Eigen::Matrix3d truth = misalignedGyroscope();
  const std::vector<TurnResidual> turns = {turnAbout({1, 0, 0}, 90.0, 1.5, truth, 1),
                                           turnAbout({0.2, 0.9, -0.4}, 180.0, 3.0, truth, 2),
                                           turnAbout({-0.5, 0.3, 0.8}, 45.0, 0.8, truth, 3)};
  const Eigen::Matrix3d cross_axis = (Eigen::Matrix3d() << 1.01, 0.02, -0.015, -0.01, 0.985, 0.025, 0.018, -0.022, 1.03).finished();
  for (const auto& [what, g] : {std::pair{"the identity (the solve's start)", Eigen::Matrix3d::Identity().eval()},
                                std::pair{"the true matrix", truth}, std::pair{"cross-axis 2 %", cross_axis}}) {
    for (size_t k = 0; k < turns.size(); ++k) {
      SCOPED_TRACE(std::string(what) + ", turn " + std::to_string(k));
      Eigen::Matrix<double, 3, 3, Eigen::RowMajor> row_major = g;
      std::unique_ptr<ceres::CostFunction> cost(TurnResidual::create(turns[k]));
      expectJacobiansMatchNumeric(*cost, {row_major.data()});
    }
  }
}

TEST(GyroAlignment, TheTestTurnsMisfitTheirMatrixByTheHoldsNoiseOnly) {
  const Eigen::Matrix3d truth = misalignedGyroscope();
  const TurnResidual turn = turnAbout({0.2, 0.9, -0.4}, 180.0, 3.0, truth, 2);
  const auto misfit_deg = [&](const Eigen::Matrix3d& g) {  // rms over the turn's two directions
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> row_major = g;
    Eigen::Matrix<double, 6, 1> r;
    turn(row_major.data(), r.data());
    return r.norm() / std::sqrt(2.0) * kRadToDeg;
  };
  EXPECT_GT(misfit_deg(truth), 0.02);
  EXPECT_LT(misfit_deg(truth), 0.2);
  EXPECT_GT(misfit_deg(Eigen::Matrix3d::Identity()), 0.5);  // 180 deg, gains 2 % apart
}
