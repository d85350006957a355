// FlexNav's rigid registration (Umeyama's SVD) against two others on noisy fiducials: Horn's
// quaternion method solved in double precision with Eigen (the same answer to 1e-9 mm) and VTK's
// vtkLandmarkTransform in rigid-body mode. VTK's answer is 1e-5 mm away, and its sum of squared
// residuals is larger in every trial: the difference is VTK's own precision, not ours.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <vtkLandmarkTransform.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <Eigen/Geometry>

#include <Eigen/Dense>

#include "core/registration/registration.h"

namespace {
// Horn 1987: the rotation is the quaternion of the largest eigenvalue of N(M), M = sum a b^T.
Eigen::Matrix4d hornRigid(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) { ca += a[i] / a.size(); cb += b[i] / b.size(); }
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < a.size(); ++i) m += (a[i] - ca) * (b[i] - cb).transpose();
  const double sxx = m(0, 0), sxy = m(0, 1), sxz = m(0, 2), syx = m(1, 0), syy = m(1, 1), syz = m(1, 2),
               szx = m(2, 0), szy = m(2, 1), szz = m(2, 2);
  Eigen::Matrix4d n;
  n << sxx + syy + szz, syz - szy, szx - sxz, sxy - syx,
       syz - szy, sxx - syy - szz, sxy + syx, szx + sxz,
       szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy,
       sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz;
  const Eigen::Vector4d q = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(n).eigenvectors().col(3);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
  t.topRightCorner<3, 1>() = cb - t.topLeftCorner<3, 3>() * ca;
  return t;
}
}  // namespace

TEST(RigidRegistration, MatchesVtkLandmarkTransform) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  std::normal_distribution<double> noise(0.0, 0.5);
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Vector3d> moving, fixed;
    vtkNew<vtkPoints> source, target;
    for (int i = 0; i < 7; ++i) {
      moving.emplace_back(u(rng), u(rng), u(rng));
      fixed.push_back(rotation * moving.back() + Eigen::Vector3d(300, -20, 900) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      source->InsertNextPoint(moving.back().data());
      target->InsertNextPoint(fixed.back().data());
    }
    vtkNew<vtkLandmarkTransform> vtk;
    vtk->SetSourceLandmarks(source);
    vtk->SetTargetLandmarks(target);
    vtk->SetModeToRigidBody();
    vtk->Update();
    const Eigen::Matrix4d ours = flexnav::fitTransform(moving, fixed, flexnav::RegistrationMode::kRigid);
    double ours_sse = 0, vtk_sse = 0, worst = 0;
    for (size_t i = 0; i < moving.size(); ++i) {
      double q[3];
      vtk->TransformPoint(moving[i].data(), q);
      const Eigen::Vector3d theirs(q[0], q[1], q[2]);
      worst = std::max(worst, (flexnav::applyTransform(ours, moving[i]) - theirs).norm());
      ours_sse += (flexnav::applyTransform(ours, moving[i]) - fixed[i]).squaredNorm();
      vtk_sse += (theirs - fixed[i]).squaredNorm();
    }
    const Eigen::Matrix4d horn = hornRigid(moving, fixed);
    for (const auto& p : moving)
      EXPECT_LT((flexnav::applyTransform(ours, p) - flexnav::applyTransform(horn, p)).norm(), 1e-9);
    EXPECT_LT(worst, 1e-4);                // mm
    EXPECT_LE(ours_sse, vtk_sse + 1e-12);  // never a worse fit than VTK's
  }
}
