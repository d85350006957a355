#include "core/calibration/ellipsoid_model.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace flexnav {

std::string toString(EllipsoidModel model) { return model == EllipsoidModel::kPaper ? "paper" : "full"; }

EllipsoidModel ellipsoidModelFromString(const std::string& name) {
  if (name == "paper") return EllipsoidModel::kPaper;
  if (name == "full") return EllipsoidModel::kFull;
  throw std::invalid_argument("unknown calibration model '" + name + "' (paper or full)");
}

double relativeNormSpread(const std::vector<Eigen::Vector3d>& samples) {
  if (samples.empty()) return 0.0;
  double mean = 0.0;
  for (const auto& s : samples) mean += s.norm();
  mean /= samples.size();
  double sum_squares = 0.0;
  for (const auto& s : samples) sum_squares += (s.norm() - mean) * (s.norm() - mean);
  return std::sqrt(sum_squares / samples.size()) / mean;
}

namespace {

constexpr const char* kRotateAdvice = "rotate the sensor through more orientations";

// Rows of the quadric design matrix; samples are centred and scaled first for conditioning.
Eigen::VectorXd quadricRow(const Eigen::Vector3d& p, EllipsoidModel model) {
  const double x = p.x(), y = p.y(), z = p.z();
  Eigen::VectorXd row(model == EllipsoidModel::kFull ? 9 : 6);
  if (model == EllipsoidModel::kFull) row << x * x, y * y, z * z, 2 * x * y, 2 * x * z, 2 * y * z, 2 * x, 2 * y, 2 * z;
  else row << x * x, y * y, z * z, 2 * x, 2 * y, 2 * z;
  return row;
}

Eigen::Matrix3d symmetricSqrt(const Eigen::Matrix3d& a) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(a);
  return eig.eigenvectors() * eig.eigenvalues().cwiseSqrt().asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

EllipsoidCalibration fitEllipsoidAlgebraic(const std::vector<Eigen::Vector3d>& samples,
                                           EllipsoidModel model, double reference_norm) {
  const int unknowns = model == EllipsoidModel::kFull ? 9 : 6;
  if (static_cast<int>(samples.size()) < 2 * unknowns)
    throw std::invalid_argument("too few samples (" + std::to_string(samples.size()) + ") to fit the " +
                                toString(model) + " model: " + kRotateAdvice);
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& s : samples) centre += s;
  centre /= samples.size();
  double scale = 0.0;
  for (const auto& s : samples) scale = std::max(scale, (s - centre).norm());
  if (!(scale > 0.0)) throw std::invalid_argument(std::string("all samples are identical: ") + kRotateAdvice);

  Eigen::MatrixXd design(samples.size(), unknowns);
  for (size_t i = 0; i < samples.size(); ++i) design.row(i) = quadricRow((samples[i] - centre) / scale, model);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  if (sv(sv.size() - 1) < 1e-6 * sv(0))
    throw std::invalid_argument(std::string("samples do not determine an ellipsoid (one orientation or one plane): ") +
                                kRotateAdvice);
  const Eigen::VectorXd p = svd.solve(Eigen::VectorXd::Ones(samples.size()));

  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d v;
  if (model == EllipsoidModel::kFull) {
    a << p(0), p(3), p(4), p(3), p(1), p(5), p(4), p(5), p(2);
    v << p(6), p(7), p(8);
  } else {
    a.diagonal() << p(0), p(1), p(2);
    v << p(3), p(4), p(5);
  }
  const Eigen::Vector3d c = -a.ldlt().solve(v);
  const double k = 1.0 + c.dot(a * c);
  const Eigen::Matrix3d shape = a / k;  // (u - c)^T shape (u - c) = 1 in scaled coordinates
  if (!(k > 0.0) || shape.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() <= 0.0)
    throw std::invalid_argument(std::string("samples do not lie on an ellipsoid: ") + kRotateAdvice);

  EllipsoidCalibration cal;
  cal.model = model;
  cal.reference_norm = reference_norm;
  cal.offset = centre + scale * c;
  cal.matrix = (reference_norm / scale) * symmetricSqrt(shape);
  return cal;
}

}  // namespace flexnav
