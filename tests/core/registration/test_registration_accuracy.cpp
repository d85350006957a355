// A registration's accuracy at its targets (core/registration/registration_accuracy.h), on four
// fiducials in a square of side 10*sqrt(2) mm about the origin, where Fitzpatrick's prediction is
// worked by hand: the principal axes are x, y and z, the fiducials' RMS distances from them
// sqrt(50), sqrt(50) and 10 mm.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/common/units.h"
#include "core/registration/registration_accuracy.h"

using namespace flexnav;

namespace {

const std::vector<Eigen::Vector3d> kSquare{{10, 0, 0}, {-10, 0, 0}, {0, 10, 0}, {0, -10, 0}};

RegistrationResult withFre(double fre_rms_mm, const Eigen::Matrix4d& moving_to_fixed = Eigen::Matrix4d::Identity()) {
  RegistrationResult r;
  r.moving_to_fixed = moving_to_fixed;
  r.residuals_mm.assign(kSquare.size(), fre_rms_mm);
  r.fre_rms_mm = fre_rms_mm;
  return r;
}

}  // namespace

TEST(RegistrationAccuracy, TheFleFromTheFreIsFitzpatricksExpectation) {
  for (size_t n : {3, 4, 6, 20}) {
    const double fle = fleFromFre_mm(0.5, n);
    EXPECT_NEAR(fle * fle, 0.25 * n / (n - 2.0), 1e-12) << n;  // FLE^2 = FRE^2 N / (N - 2)
  }
  EXPECT_DOUBLE_EQ(fleFromFre_mm(1.0, 6), std::sqrt(1.5));
  EXPECT_DOUBLE_EQ(fleFromFre_mm(1.0, 2), std::sqrt(2.0));  // N - 2 taken as 1
}

TEST(RegistrationAccuracy, PredictedAndTrueTreAtTheTargets) {
  // Registered a quarter turn about z off the truth (the identity): the error at (10, 0, 0) is
  // the chord 10 sqrt(2), at the centre none.
  const Eigen::Matrix4d turned = Eigen::Affine3d(Eigen::AngleAxisd(90.0 * kDegToRad, Eigen::Vector3d::UnitZ())).matrix();
  const RegistrationAccuracy a =
      accuracyAtTargets(withFre(0.5, turned), kSquare, Eigen::Isometry3d::Identity(), {{0, 0, 0}, {10, 0, 0}});
  EXPECT_EQ(a.fiducials, 4);
  EXPECT_DOUBLE_EQ(a.fre_rms_mm, 0.5);
  EXPECT_NEAR(a.true_tre_max_mm, 10.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(a.true_tre_rms_mm, 10.0, 1e-9);
  // FLE^2 = 0.25 * 4 / 2 = 0.5; TRE^2 = FLE^2 / 4 (1 + 1/3 sum d_k^2 / f_k^2): at the centre
  // FLE^2 / 4, at (10, 0, 0) FLE^2 / 4 (1 + (100/50 + 100/100) / 3) = FLE^2 / 2.
  EXPECT_NEAR(a.predicted_tre_rms_mm, std::sqrt((0.5 / 4 + 0.5 / 2) / 2), 1e-12);
  EXPECT_THROW(accuracyAtTargets(withFre(0.5), kSquare, Eigen::Isometry3d::Identity(), {}), std::invalid_argument);
}

TEST(RegistrationAccuracy, TwoRegistrationsComposedAddTheirPredictedErrors) {
  // A to C composed as the identity, truly 2 mm along z; the target at A's centre is at (0, 0, 2)
  // in C, 2 mm from C's fiducials' x and y axes.
  const Eigen::Isometry3d true_a_to_c(Eigen::Translation3d(0, 0, 2));
  const RegistrationAccuracy a = composedAccuracyAtTargets(withFre(0.5), kSquare, withFre(1.0), kSquare,
                                                           Eigen::Matrix4d::Identity(), true_a_to_c, {{0, 0, 0}});
  EXPECT_EQ(a.fiducials, 0);
  EXPECT_EQ(a.fre_rms_mm, 0.0);
  EXPECT_NEAR(a.true_tre_rms_mm, 2.0, 1e-12);
  EXPECT_NEAR(a.true_tre_max_mm, 2.0, 1e-12);
  // FLE^2 0.5 and 2; the first at its centre 0.5 / 4, the second 2 / 4 (1 + (4/50 + 4/50) / 3).
  EXPECT_NEAR(a.predicted_tre_rms_mm, std::sqrt(0.5 / 4 + 2.0 / 4 * (1.0 + 8.0 / 150.0)), 1e-12);
}
