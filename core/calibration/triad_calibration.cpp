#include "core/calibration/triad_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "core/calibration/calibration_residuals.h"
#include "core/calibration/still_detector.h"
#include "core/common/units.h"

namespace flexnav {

namespace {

constexpr const char* kRotateAdvice = "rotate the sensor through more orientations";
constexpr int kMinimumSamples = 30;
constexpr double kMaxSeedSpread = 0.2;  // relative norm spread of the algebraic fit

std::string percent(double fraction) {
  std::ostringstream s;
  s.precision(3);
  s << 100.0 * fraction << " %";
  return s.str();
}

std::vector<Eigen::Vector3d> select(const std::vector<Eigen::Vector3d>& x, const std::vector<bool>& keep) {
  std::vector<Eigen::Vector3d> out;
  for (size_t i = 0; i < x.size(); ++i)
    if (keep[i]) out.push_back(x[i]);
  return out;
}

std::vector<Eigen::Vector3d> applyAll(const EllipsoidCalibration& c, const std::vector<Eigen::Vector3d>& x) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(x.size());
  for (const auto& v : x) out.push_back(c.apply(v));
  return out;
}

// Eigenvalues of the scatter of calibrated directions: (1/3, 1/3, 1/3) for a full sphere, one
// near 0 for a single plane, two near 0 for one orientation or a small cap.
void refuseWeakCoverage(const std::vector<Eigen::Vector3d>& calibrated) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& v : calibrated) {
    const Eigen::Vector3d u = v.normalized();
    scatter += u * u.transpose();
  }
  scatter /= calibrated.size();
  const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  if (eig(1) < 0.05)
    throw std::invalid_argument(std::string("samples cover only a small cap of the sphere: ") + kRotateAdvice);
  if (eig(0) < 0.02)
    throw std::invalid_argument(std::string("samples lie in one plane (rotation about one axis only): ") + kRotateAdvice);
}

void refine(EllipsoidCalibration& cal, const std::vector<Eigen::Vector3d>& samples, double huber,
            TriadCalibrationReport& report) {
  const Eigen::Matrix3d& m = cal.matrix;
  double matrix_parameters[6] = {m(0, 0), m(1, 1), m(2, 2), m(0, 1), m(0, 2), m(1, 2)};
  double offset[3] = {cal.offset.x(), cal.offset.y(), cal.offset.z()};
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(huber);
  for (const auto& s : samples)
    problem.AddResidualBlock(cal.model == EllipsoidModel::kFull
                                 ? NormResidualFull::create(s, cal.reference_norm)
                                 : NormResidualPaper::create(s, cal.reference_norm),
                             &loss, offset, matrix_parameters);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  report.converged = summary.termination_type == ceres::CONVERGENCE;
  report.iterations = static_cast<int>(summary.iterations.size()) - 1;
  cal.offset = Eigen::Vector3d(offset[0], offset[1], offset[2]);
  const double* p = matrix_parameters;
  if (cal.model == EllipsoidModel::kFull) cal.matrix << p[0], p[3], p[4], p[3], p[1], p[5], p[4], p[5], p[2];
  else cal.matrix = Eigen::Vector3d(p[0], p[1], p[2]).asDiagonal();
}

// What ArduPilot and NXP flag: offsets and anisotropy beyond what the part can have, a fit
// that leaves large norm errors.
void warnIfImplausible(const TriadCalibrationReport& r, SensorKind kind, double raw_radius,
                       std::vector<std::string>& warnings) {
  const double offset_limit = kind == SensorKind::kAccelerometer ? 0.2 : kind == SensorKind::kMagnetometer ? 1.5 : 0.5;
  const double anisotropy_limit = kind == SensorKind::kAccelerometer ? 1.1 : 1.5;
  const double offset_fraction = r.calibration.offset.norm() / raw_radius;
  if (offset_fraction > offset_limit)
    warnings.push_back("offset is " + percent(offset_fraction) + " of the measured radius: implausible for this "
                       "sensor, check the units and the data");
  const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(r.calibration.matrix).singularValues();
  if (sv(0) / sv(2) > anisotropy_limit)
    warnings.push_back("axis gains differ by " + percent(sv(0) / sv(2) - 1.0) + ": implausible for this sensor");
  if (r.rms_norm_error_rel > 0.02)
    warnings.push_back("norm error after calibration is " + percent(r.rms_norm_error_rel) +
                       ": samples taken while moving, or a magnetic disturbance nearby");
  if (!r.converged) warnings.push_back("Levenberg-Marquardt did not converge in 100 iterations");
}

}  // namespace

std::vector<bool> detectSaturated(const std::vector<Eigen::Vector3d>& raw, double full_scale) {
  std::vector<bool> saturated(raw.size(), false);
  if (raw.empty()) return saturated;
  for (int axis = 0; axis < 3; ++axis) {
    double lo = full_scale > 0.0 ? -0.999 * full_scale : INFINITY;
    double hi = full_scale > 0.0 ? 0.999 * full_scale : -INFINITY;
    if (full_scale <= 0.0) {
      for (const auto& v : raw) { lo = std::min(lo, v[axis]); hi = std::max(hi, v[axis]); }
      const size_t needed = std::max<size_t>(5, raw.size() / 100);
      const auto at = [&](double level) {
        return static_cast<size_t>(std::count_if(raw.begin(), raw.end(), [&](const Eigen::Vector3d& v) { return v[axis] == level; }));
      };
      if (at(lo) < needed) lo = -INFINITY;
      if (at(hi) < needed) hi = INFINITY;
    }
    for (size_t i = 0; i < raw.size(); ++i)
      if (raw[i][axis] <= lo || raw[i][axis] >= hi) saturated[i] = true;
  }
  return saturated;
}

double referenceNormOfUnits(SensorKind kind, const std::vector<Eigen::Vector3d>& raw) {
  if (kind != SensorKind::kAccelerometer) return 0.0;
  double mean = 0.0;
  for (const auto& v : raw) mean += std::isfinite(v.norm()) ? v.norm() / raw.size() : 0.0;
  if (std::abs(mean - 1.0) < 0.2) return 1.0;
  if (std::abs(mean / kStandardGravity_mps2 - 1.0) < 0.2) return kStandardGravity_mps2;
  return 0.0;
}

TriadCalibrationReport calibrateTriad(const std::vector<Eigen::Vector3d>& raw,
                                      const TriadCalibrationSettings& settings) {
  TriadCalibrationReport report;
  report.samples_total = static_cast<int>(raw.size());
  if (raw.empty()) throw std::invalid_argument("no samples");
  for (size_t i = 0; i < raw.size(); ++i)
    if (!raw[i].allFinite())
      throw std::invalid_argument("sample " + std::to_string(i + 1) + " is not a number (NaN or infinite)");

  const std::vector<bool> saturated = detectSaturated(raw, settings.full_scale);
  std::vector<bool> keep(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) keep[i] = !saturated[i];
  report.saturated_dropped = static_cast<int>(std::count(saturated.begin(), saturated.end(), true));
  if (report.saturated_dropped == report.samples_total)
    throw std::invalid_argument("all samples are saturated: lower the sensor's range or the motion");
  const std::vector<Eigen::Vector3d> valid = select(raw, keep);

  std::vector<Eigen::Vector3d> used = valid;
  if (settings.static_only) {
    const std::vector<Eigen::Vector3d> still = select(valid, detectStill(valid, {settings.still_window, 4.0}));
    if (static_cast<int>(still.size()) >= std::max(kMinimumSamples, static_cast<int>(valid.size()) / 20)) used = still;
    else report.warnings.push_back("too few still samples: fitted every valid sample");
  }
  report.moving_dropped = static_cast<int>(valid.size() - used.size());
  if (static_cast<int>(used.size()) < kMinimumSamples)
    throw std::invalid_argument("too few samples (" + std::to_string(used.size()) + ", need " +
                                std::to_string(kMinimumSamples) + "): " + kRotateAdvice);
  report.samples_used = static_cast<int>(used.size());

  // Seed: the algebraic fit, at the reference norm or normalised to the fit's mean radius
  // (the fit's matrix is proportional to the norm it is scaled to).
  EllipsoidCalibration cal = fitEllipsoidAlgebraic(used, settings.model, 1.0);
  const double raw_radius = std::cbrt(1.0 / cal.matrix.determinant());
  cal.reference_norm = settings.reference_norm > 0.0 ? settings.reference_norm : raw_radius;
  cal.matrix *= cal.reference_norm;
  report.algebraic_rms_norm_error_rel = relativeNormSpread(applyAll(cal, used));
  // Samples around one orientation fill a small volume, and a quadric through that noise is
  // no surface: their norms scatter by tens of percent.
  if (report.algebraic_rms_norm_error_rel > kMaxSeedSpread)
    throw std::invalid_argument("samples do not lie on an ellipsoid surface (one orientation, or too much motion): " +
                                std::string(kRotateAdvice));
  refuseWeakCoverage(applyAll(cal, used));

  const double huber = std::max(1e-3, 3.0 * report.algebraic_rms_norm_error_rel);
  refine(cal, used, huber, report);
  report.calibration = cal;
  report.rms_norm_error_rel = relativeNormSpread(applyAll(cal, used));
  report.rms_norm_error_rel_raw = relativeNormSpread(used);
  report.rms_norm_error_rel_all = relativeNormSpread(applyAll(cal, valid));
  if (report.saturated_dropped > 0)
    report.warnings.push_back(std::to_string(report.saturated_dropped) + " saturated samples dropped");
  warnIfImplausible(report, settings.kind, raw_radius, report.warnings);
  return report;
}

}  // namespace flexnav
