#include "core/registration/registration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace flexnav {

std::string toString(RegistrationMode mode) {
  switch (mode) {
    case RegistrationMode::kRigid: return "rigid";
    case RegistrationMode::kSimilarity: return "similarity";
    case RegistrationMode::kAffine: return "affine";
  }
  return "rigid";
}

RegistrationMode registrationModeFromString(const std::string& name) {
  if (name == "rigid") return RegistrationMode::kRigid;
  if (name == "similarity") return RegistrationMode::kSimilarity;
  if (name == "affine") return RegistrationMode::kAffine;
  throw std::invalid_argument("unknown registration mode '" + name + "' (rigid, similarity or affine)");
}

Eigen::Vector3d applyTransform(const Eigen::Matrix4d& t, const Eigen::Vector3d& p) {
  return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>();
}

namespace {

Eigen::Matrix3Xd columns(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd m(3, points.size());
  for (size_t i = 0; i < points.size(); ++i) m.col(i) = points[i];
  return m;
}

// Singular values of the centred configuration, largest first (their spread along its axes).
Eigen::Vector3d configurationSpread(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Matrix3Xd m = columns(points);
  m.colwise() -= m.rowwise().mean();
  return Eigen::JacobiSVD<Eigen::Matrix3Xd>(m).singularValues();
}

void refuseDegenerate(const std::vector<Eigen::Vector3d>& points, RegistrationMode mode, const char* which) {
  const size_t needed = mode == RegistrationMode::kAffine ? 4 : 3;
  if (points.size() < needed)
    throw std::invalid_argument(std::string(which) + ": " + std::to_string(points.size()) + " fiducials; " +
                                toString(mode) + " registration needs at least " + std::to_string(needed));
  for (size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite())
      throw std::invalid_argument(std::string(which) + ": fiducial " + std::to_string(i + 1) + " is not a number");
    for (size_t j = 0; j < i; ++j)
      if ((points[i] - points[j]).norm() < 1e-6)
        throw std::invalid_argument(std::string(which) + ": fiducials " + std::to_string(j + 1) + " and " +
                                    std::to_string(i + 1) + " are at the same place");
  }
  const Eigen::Vector3d spread = configurationSpread(points);
  const double tolerance = 1e-6 * spread(0);
  if (mode != RegistrationMode::kAffine && spread(1) <= tolerance)
    throw std::invalid_argument(std::string(which) + ": fiducials are collinear: the rotation about their line "
                                "is undetermined; add a fiducial off the line");
  if (mode == RegistrationMode::kAffine && spread(2) <= tolerance)
    throw std::invalid_argument(std::string(which) + ": fiducials are coplanar: an affine transform needs "
                                "points off their plane (or use rigid)");
}

// Paper eq. 13 with homogeneous columns A (moving) and B (fixed): T = B A^T (A A^T)^-1.
Eigen::Matrix4d affineLeastSquares(const Eigen::Matrix3Xd& moving, const Eigen::Matrix3Xd& fixed) {
  Eigen::Matrix4Xd a(4, moving.cols()), b(4, fixed.cols());
  a << moving, Eigen::RowVectorXd::Ones(moving.cols());
  b << fixed, Eigen::RowVectorXd::Ones(fixed.cols());
  Eigen::Matrix4d t = (b * a.transpose()) * (a * a.transpose()).inverse();
  t.row(3) << 0, 0, 0, 1;
  return t;
}

void warnAboutOutlier(RegistrationResult& r, const std::vector<std::string>& labels) {
  std::vector<double> finite;
  size_t worst = 0;
  for (size_t i = 0; i < r.leave_one_out_mm.size(); ++i) {
    const double e = r.leave_one_out_mm[i];
    if (!std::isfinite(e)) continue;
    finite.push_back(e);
    if (!std::isfinite(r.leave_one_out_mm[worst]) || e > r.leave_one_out_mm[worst]) worst = i;
  }
  if (finite.size() < 4) return;
  std::nth_element(finite.begin(), finite.begin() + finite.size() / 2, finite.end());
  const double median = finite[finite.size() / 2];
  const double error = r.leave_one_out_mm[worst];
  if (error > 3.0 * median && error > 1e-6) {
    const std::string name = worst < labels.size() ? labels[worst] : "fiducial " + std::to_string(worst + 1);
    r.warnings.push_back(name + " may be an outlier: the others predict it " + std::to_string(error) +
                         " mm off (median " + std::to_string(median) + " mm); check it or leave it out");
  }
}

}  // namespace

Eigen::Matrix4d fitTransform(const std::vector<Eigen::Vector3d>& moving, const std::vector<Eigen::Vector3d>& fixed,
                             RegistrationMode mode) {
  const Eigen::Matrix3Xd m = columns(moving), f = columns(fixed);
  if (mode == RegistrationMode::kAffine) return affineLeastSquares(m, f);
  // Umeyama 1991: the SVD solution with the reflection excluded, as Eigen implements it.
  return Eigen::umeyama(m, f, mode == RegistrationMode::kSimilarity);
}

RegistrationResult registerFiducials(const std::vector<Eigen::Vector3d>& moving,
                                     const std::vector<Eigen::Vector3d>& fixed, RegistrationMode mode,
                                     const std::vector<std::string>& labels) {
  if (moving.size() != fixed.size())
    throw std::invalid_argument("moving and fixed fiducials differ in number (" + std::to_string(moving.size()) +
                                " and " + std::to_string(fixed.size()) + ")");
  refuseDegenerate(moving, mode, "moving");
  refuseDegenerate(fixed, mode, "fixed");
  RegistrationResult r;
  r.mode = mode;
  r.moving_to_fixed = fitTransform(moving, fixed, mode);
  double sum_squares = 0.0;
  for (size_t i = 0; i < moving.size(); ++i) {
    r.residuals_mm.push_back((applyTransform(r.moving_to_fixed, moving[i]) - fixed[i]).norm());
    sum_squares += r.residuals_mm.back() * r.residuals_mm.back();
  }
  r.fre_rms_mm = std::sqrt(sum_squares / moving.size());
  const size_t needed = mode == RegistrationMode::kAffine ? 4 : 3;
  if (moving.size() > needed) {
    for (size_t i = 0; i < moving.size(); ++i) {
      std::vector<Eigen::Vector3d> m = moving, f = fixed;
      m.erase(m.begin() + i);
      f.erase(f.begin() + i);
      const Eigen::Vector3d spread = configurationSpread(m);
      const bool degenerate = mode == RegistrationMode::kAffine ? spread(2) <= 1e-6 * spread(0) : spread(1) <= 1e-6 * spread(0);
      r.leave_one_out_mm.push_back(degenerate ? NAN : (applyTransform(fitTransform(m, f, mode), moving[i]) - fixed[i]).norm());
    }
  }
  warnAboutOutlier(r, labels);
  if (mode == RegistrationMode::kAffine && moving.size() == 4)
    r.warnings.push_back("affine with 4 fiducials fits them exactly: FRE is 0 and says nothing; use rigid or add fiducials");
  return r;
}

double predictedTre_mm(const std::vector<Eigen::Vector3d>& fiducials, const Eigen::Vector3d& target,
                       double fle_rms_mm) {
  const Eigen::Matrix3Xd m = columns(fiducials);
  const Eigen::Vector3d centroid = m.rowwise().mean();
  const Eigen::Matrix3Xd centred = m.colwise() - centroid;
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred, Eigen::ComputeFullU);
  const Eigen::Matrix3d axes = svd.matrixU();  // principal axes as columns
  const double n = static_cast<double>(fiducials.size());
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d axis = axes.col(k);
    auto distance_sq = [&](const Eigen::Vector3d& p) { return (p - p.dot(axis) * axis).squaredNorm(); };
    double f_sq = 0.0;
    for (int i = 0; i < centred.cols(); ++i) f_sq += distance_sq(centred.col(i));
    f_sq /= n;
    sum += distance_sq(target - centroid) / f_sq;
  }
  return std::sqrt(fle_rms_mm * fle_rms_mm / n * (1.0 + sum / 3.0));
}

PredictedTre predictedTre(const std::vector<Eigen::Vector3d>& fiducials, const std::vector<Eigen::Vector3d>& targets,
                          double fle_rms_mm) {
  if (targets.empty()) throw std::invalid_argument("no targets for the predicted TRE");
  PredictedTre tre;
  double sum_squares = 0.0;
  for (const Eigen::Vector3d& t : targets) {
    tre.at_targets_mm.push_back(predictedTre_mm(fiducials, t, fle_rms_mm));
    sum_squares += tre.at_targets_mm.back() * tre.at_targets_mm.back();
  }
  tre.rms_mm = std::sqrt(sum_squares / targets.size());
  return tre;
}

Eigen::Vector3d centroidOf(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) throw std::invalid_argument("no points have no centroid");
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : points) c += p / static_cast<double>(points.size());
  return c;
}

}  // namespace flexnav
