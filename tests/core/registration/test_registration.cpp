#include <gtest/gtest.h>

#include "tests/error_text.h"

#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "core/registration/transform_graph.h"
#include "core/registration/registration.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {

// Six fiducials on a cradle-sized object (mm), not coplanar.
std::vector<Eigen::Vector3d> cradleFiducials() {
  return {{0, 0, 0}, {120, 0, 5}, {0, 80, -4}, {110, 75, 12}, {60, 40, 45}, {-20, 50, 30}};
}

Eigen::Matrix4d knownRigid() {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  t.topRightCorner<3, 1>() << 250.0, -40.0, 1200.0;
  return t;
}

std::vector<Eigen::Vector3d> mapped(const Eigen::Matrix4d& t, const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : points) out.push_back(applyTransform(t, p));
  return out;
}

std::vector<Eigen::Vector3d> jittered(std::vector<Eigen::Vector3d> points, double sigma_per_axis, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, sigma_per_axis);
  for (auto& p : points) p += Eigen::Vector3d(n(rng), n(rng), n(rng));
  return points;
}

}  // namespace

TEST(Registration, NoiseFreePointsGiveTheExactTransform) {
  const auto moving = cradleFiducials();
  const Eigen::Matrix4d truth = knownRigid();
  for (RegistrationMode mode : {RegistrationMode::kRigid, RegistrationMode::kSimilarity, RegistrationMode::kAffine}) {
    const RegistrationResult r = registerFiducials(moving, mapped(truth, moving), mode);
    EXPECT_LT((r.moving_to_fixed - truth).cwiseAbs().maxCoeff(), 1e-9) << toString(mode);
    EXPECT_LT(r.fre_rms_mm, 1e-9);
  }
  // Similarity recovers a scale; affine a general linear part.
  Eigen::Matrix4d scaled = knownRigid();
  scaled.topLeftCorner<3, 3>() *= 1.07;
  EXPECT_LT((registerFiducials(moving, mapped(scaled, moving), RegistrationMode::kSimilarity).moving_to_fixed - scaled)
                .cwiseAbs().maxCoeff(), 1e-9);
  Eigen::Matrix4d sheared = knownRigid();
  sheared(0, 1) += 0.1;
  sheared(2, 0) -= 0.05;
  EXPECT_LT((registerFiducials(moving, mapped(sheared, moving), RegistrationMode::kAffine).moving_to_fixed - sheared)
                .cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Registration, RigidNeverReflects) {
  auto moving = cradleFiducials();
  std::vector<Eigen::Vector3d> mirrored;
  for (const auto& p : moving) mirrored.emplace_back(-p.x(), p.y(), p.z());
  const RegistrationResult r = registerFiducials(moving, mirrored, RegistrationMode::kRigid);
  const Eigen::Matrix3d rotation = r.moving_to_fixed.topLeftCorner<3, 3>();
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
  EXPECT_GT(r.fre_rms_mm, 1.0);  // a mirror image cannot be matched by a rotation
}

TEST(Registration, PredictedTreAgreesWithMonteCarloWithin15Percent) {
  const auto moving = cradleFiducials();
  const Eigen::Matrix4d truth = knownRigid();
  const auto fixed = mapped(truth, moving);
  const double fle_rms = 0.5;  // mm, RMS of the 3D error: 0.5 / sqrt(3) per axis
  std::mt19937_64 rng(3);
  for (const Eigen::Vector3d target : {Eigen::Vector3d(60, 40, 20), Eigen::Vector3d(400, 300, -100)}) {
    double sum_squares = 0.0;
    const int trials = 4000;
    for (int k = 0; k < trials; ++k) {
      const Eigen::Matrix4d t = fitTransform(jittered(moving, fle_rms / std::sqrt(3.0), rng),
                                             jittered(fixed, 0.0, rng), RegistrationMode::kRigid);
      sum_squares += (applyTransform(t, target) - applyTransform(truth, target)).squaredNorm();
    }
    const double monte_carlo = std::sqrt(sum_squares / trials);
    const double predicted = predictedTre_mm(moving, target, fle_rms);
    EXPECT_NEAR(predicted, monte_carlo, 0.15 * monte_carlo) << target.transpose();
  }
}

TEST(Registration, PredictedTreIsFleOverRootNAtTheCentroidAndItsRmsOverTargetsIsTheirs) {
  const auto fiducials = cradleFiducials();
  const Eigen::Vector3d centroid = centroidOf(fiducials);
  EXPECT_LT((centroid - Eigen::Vector3d(45.0, 245.0 / 6.0, 88.0 / 6.0)).norm(), 1e-12);
  const Eigen::Vector3d far(400, 300, -100);
  const PredictedTre tre = predictedTre(fiducials, {centroid, far}, 0.6);
  ASSERT_EQ(tre.at_targets_mm.size(), 2u);
  EXPECT_NEAR(tre.at_targets_mm[0], 0.6 / std::sqrt(6.0), 1e-12);  // no distance from any principal axis
  EXPECT_DOUBLE_EQ(tre.at_targets_mm[1], predictedTre_mm(fiducials, far, 0.6));
  EXPECT_GT(tre.at_targets_mm[1], 3.0 * tre.at_targets_mm[0]);
  EXPECT_NEAR(tre.rms_mm, std::hypot(tre.at_targets_mm[0], tre.at_targets_mm[1]) / std::sqrt(2.0), 1e-12);
  EXPECT_NE(errorOf<std::invalid_argument>([&] { predictedTre(fiducials, {}, 0.6); }), "");
  EXPECT_NE(errorOf<std::invalid_argument>([] { centroidOf({}); }), "");
}

TEST(Registration, AffineOverfitsNoisyFiducials) {
  // Same fiducials, same noise: the affine transform's 12 parameters follow the noise, so its
  // error away from the fiducials (TRE) is larger than rigid's, while its FRE is smaller.
  const auto moving = cradleFiducials();
  const Eigen::Matrix4d truth = knownRigid();
  const auto fixed = mapped(truth, moving);
  const Eigen::Vector3d target(300, 200, -150);  // e.g. the instrument tip, away from the cradle
  std::mt19937_64 rng(4);
  double rigid_tre = 0, affine_tre = 0, rigid_fre = 0, affine_fre = 0;
  for (int k = 0; k < 500; ++k) {
    const auto noisy = jittered(fixed, 0.3, rng);
    const RegistrationResult rigid = registerFiducials(moving, noisy, RegistrationMode::kRigid);
    const RegistrationResult affine = registerFiducials(moving, noisy, RegistrationMode::kAffine);
    rigid_tre += (applyTransform(rigid.moving_to_fixed, target) - applyTransform(truth, target)).squaredNorm();
    affine_tre += (applyTransform(affine.moving_to_fixed, target) - applyTransform(truth, target)).squaredNorm();
    rigid_fre += rigid.fre_rms_mm * rigid.fre_rms_mm;
    affine_fre += affine.fre_rms_mm * affine.fre_rms_mm;
  }
  EXPECT_GT(std::sqrt(affine_tre), 1.5 * std::sqrt(rigid_tre));
  EXPECT_LT(affine_fre, rigid_fre);
}

TEST(Registration, LeaveOneOutFindsTheBadFiducial) {
  const auto moving = cradleFiducials();
  auto fixed = mapped(knownRigid(), moving);
  std::mt19937_64 rng(5);
  fixed = jittered(fixed, 0.1, rng);
  fixed[3] += Eigen::Vector3d(4.0, -3.0, 0.0);  // a misplaced digitizer point
  const RegistrationResult r = registerFiducials(moving, fixed, RegistrationMode::kRigid,
                                                 {"F1", "F2", "F3", "F4", "F5", "F6"});
  ASSERT_EQ(r.leave_one_out_mm.size(), 6u);
  EXPECT_EQ(std::max_element(r.leave_one_out_mm.begin(), r.leave_one_out_mm.end()) - r.leave_one_out_mm.begin(), 3);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("F4 may be an outlier"), std::string::npos);
}

TEST(Registration, RefusesWhatCannotBeRegistered) {
  const auto good = cradleFiducials();
  const auto fit = [](std::vector<Eigen::Vector3d> m, RegistrationMode mode) {
    return [m, mode] { registerFiducials(m, m, mode); };
  };
  EXPECT_NE(errorOf(fit({good[0], good[1]}, RegistrationMode::kRigid)).find("needs at least 3"), std::string::npos);
  EXPECT_NE(errorOf(fit({good[0], good[1], good[2]}, RegistrationMode::kAffine)).find("needs at least 4"), std::string::npos);
  EXPECT_NE(errorOf(fit({good[0], good[1], good[1], good[2]}, RegistrationMode::kRigid)).find("same place"), std::string::npos);
  EXPECT_NE(errorOf(fit({{0, 0, 0}, {10, 10, 10}, {20, 20, 20}, {35, 35, 35}}, RegistrationMode::kRigid)).find("collinear"),
            std::string::npos);
  EXPECT_NE(errorOf(fit({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {10, 10, 0}, {5, 3, 0}}, RegistrationMode::kAffine)).find("coplanar"),
            std::string::npos);
  // Coplanar is fine for rigid.
  EXPECT_EQ(errorOf(fit({{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {10, 10, 0}}, RegistrationMode::kRigid)), "");
  auto with_nan = good;
  with_nan[2].y() = NAN;
  EXPECT_NE(errorOf(fit(with_nan, RegistrationMode::kRigid)).find("not a number"), std::string::npos);
  EXPECT_NE(errorOf([&] { registerFiducials(good, {good[0], good[1], good[2]}, RegistrationMode::kRigid); }).find("differ in number"),
            std::string::npos);
  EXPECT_THROW(registrationModeFromString("projective"), std::invalid_argument);
}

TEST(TransformGraph, ComposesAlongTheGraph) {
  TransformGraph graph;
  const Eigen::Matrix4d instrument_to_tracker = knownRigid();
  Eigen::Matrix4d model_to_tracker = Eigen::Matrix4d::Identity();
  model_to_tracker.topRightCorner<3, 1>() << 10, 20, 30;
  graph.set({"InstrumentToTracker", instrument_to_tracker});
  graph.set({"ModelToTracker", model_to_tracker});
  const NamedTransform instrument_to_model = graph.get("InstrumentToModel");
  EXPECT_EQ(instrument_to_model.name, "InstrumentToModel");
  EXPECT_LT((instrument_to_model.matrix - model_to_tracker.inverse() * instrument_to_tracker).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((graph.get("TrackerToInstrument").matrix * instrument_to_tracker - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(),
            1e-12);
  EXPECT_EQ(graph.get("ModelToModel").matrix, Eigen::Matrix4d::Identity());
  EXPECT_EQ(TransformGraph::split("SensorToSegment"), std::make_pair(std::string("Sensor"), std::string("Segment")));
  EXPECT_THROW(TransformGraph::split("calibrationMatrix"), std::invalid_argument);
  EXPECT_THROW(graph.get("InstrumentToWorld"), std::invalid_argument);
  EXPECT_THROW(graph.set({"AToB", Eigen::Matrix4d::Zero()}), std::invalid_argument);
  EXPECT_THROW(graph.set({"calibrationMatrix", model_to_tracker}), std::invalid_argument);
  EXPECT_FALSE(graph.has("PatientToModel"));
}

TEST(TransformGraph, GivesARigidTransformAsAnIsometry) {
  TransformGraph graph;
  graph.set({"InstrumentToTracker", knownRigid()});
  const Eigen::Vector3d p(1, 2, 3);
  const Eigen::Vector3d in_tracker = applyTransform(knownRigid(), p);
  EXPECT_LT((graph.getIsometry("InstrumentToTracker") * p - in_tracker).norm(), 1e-12);
  EXPECT_LT((graph.getIsometry("TrackerToInstrument") * in_tracker - p).norm(), 1e-12);
}

TEST(NamedTransform, ItsInverseGoesTheOtherWay) {
  const Eigen::Matrix4d instrument_to_model = knownRigid();
  const NamedTransform model_to_instrument = NamedTransform{"InstrumentToModel", instrument_to_model}.inverse();
  EXPECT_EQ(model_to_instrument.name, "ModelToInstrument");
  EXPECT_LT((model_to_instrument.matrix * instrument_to_model - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW((NamedTransform{"registration", instrument_to_model}.inverse()), std::invalid_argument);
}
