#include "core/calibration/gyro_alignment.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <ceres/ceres.h>

#include "core/calibration/small_solve.h"
#include "core/calibration/turn_residual.h"
#include "core/common/units.h"

namespace flexnav {

namespace {

constexpr size_t kMinimumHold = 20;    // samples: a hold's directions are averaged over it
constexpr size_t kMinimumTurns = 6;    // each turn gives 4 independent equations for 9 unknowns
constexpr double kOutlier_deg = 1.0;   // a fitted turn's misfit is 0.05 to 0.2 deg
constexpr double kMaximumTurn_s = 10;  // longer, the bias's error and the noise add up
constexpr double kPlausible = 0.1;     // a matrix further than this from the identity is a broken recording
constexpr double kHoldRate_radps = 0.02;  // about 1 deg/s: a slow steady turn is quiet too, but no hold

struct Hold {
  size_t first = 0, last = 0;
  Eigen::Vector3d up, field;
};

std::vector<Hold> holdsOf(const std::vector<Eigen::Vector3d>& rates, const std::vector<Eigen::Vector3d>& accel,
                          const std::vector<Eigen::Vector3d>& mag, const std::vector<bool>& still) {
  auto held = [&](size_t i) { return still[i] && rates[i].norm() < kHoldRate_radps; };
  std::vector<Hold> holds;
  for (size_t i = 0; i < still.size();) {
    if (!held(i)) { ++i; continue; }
    Hold h{i, i, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (; i < still.size() && held(i); ++i) {
      h.last = i;
      h.up += accel[i].normalized();
      h.field += mag[i].normalized();
    }
    if (h.last - h.first + 1 < kMinimumHold) continue;
    h.up.normalize();
    h.field.normalize();
    holds.push_back(h);
  }
  return holds;
}

std::vector<TurnResidual> turnsBetween(const std::vector<Hold>& holds, const std::vector<double>& t_s,
                                       const std::vector<Eigen::Vector3d>& rates) {
  std::vector<TurnResidual> turns;
  for (size_t k = 0; k + 1 < holds.size(); ++k) {
    const size_t from = holds[k].last, to = holds[k + 1].first;
    if (t_s[to] - t_s[from] > kMaximumTurn_s) continue;
    TurnResidual turn{{}, {}, holds[k].up, holds[k].field, holds[k + 1].up, holds[k + 1].field};
    for (size_t j = from; j < to; ++j) {
      turn.rates.push_back(0.5 * (rates[j] + rates[j + 1]));
      turn.periods_s.push_back(t_s[j + 1] - t_s[j]);
    }
    turns.push_back(std::move(turn));
  }
  return turns;
}

// The rms over a turn's two directions of their error (deg).
double turnMisfit_deg(const TurnResidual& turn, const Eigen::Matrix3d& g) {
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> row_major = g;
  double r[6], sum = 0.0;
  turn(row_major.data(), r);
  for (double x : r) sum += x * x;
  return std::sqrt(sum / 2.0) * kRadToDeg;
}

double misfit_deg(const std::vector<TurnResidual>& turns, const Eigen::Matrix3d& g) {
  double sum = 0.0;
  for (const TurnResidual& turn : turns) sum += std::pow(turnMisfit_deg(turn, g), 2);
  return turns.empty() ? 0.0 : std::sqrt(sum / turns.size());
}

// The matrix fitted to `turns` from the identity; nullopt when Ceres does not converge.
std::optional<Eigen::Matrix3d> fittedMatrix(const std::vector<TurnResidual>& turns) {
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> g = Eigen::Matrix3d::Identity();
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  ceres::HuberLoss loss(0.02);  // about 1 deg
  for (const TurnResidual& turn : turns)
    problem.AddResidualBlock(TurnResidual::create(turn), &loss, g.data());
  if (!solvedSmallProblem(problem) || !g.allFinite()) return std::nullopt;
  return Eigen::Matrix3d(g);
}

std::vector<TurnResidual> fittingTurns(const std::vector<TurnResidual>& turns, const Eigen::Matrix3d& g) {
  std::vector<TurnResidual> kept;
  for (const TurnResidual& turn : turns)
    if (turnMisfit_deg(turn, g) < kOutlier_deg) kept.push_back(turn);
  return kept;
}

}  // namespace

GyroAlignment alignGyroscope(const std::vector<double>& t_s, const std::vector<Eigen::Vector3d>& rates_radps,
                             const std::vector<Eigen::Vector3d>& accel, const std::vector<Eigen::Vector3d>& mag,
                             const std::vector<bool>& still) {
  const size_t n = t_s.size();
  if (rates_radps.size() != n || accel.size() != n || mag.size() != n || still.size() != n)
    throw std::invalid_argument("the gyroscope's alignment needs one time, rate, accelerometer and magnetometer reading and still flag per sample");
  GyroAlignment a;
  const std::vector<TurnResidual> turns = turnsBetween(holdsOf(rates_radps, accel, mag, still), t_s, rates_radps);
  a.turns = static_cast<int>(turns.size());
  a.misfit_before_deg = a.misfit_after_deg = misfit_deg(turns, Eigen::Matrix3d::Identity());
  if (turns.size() < kMinimumTurns) return a;
  // Fitted to every turn, then again to those it fits (a field disturbed in a hold, a clipped rate).
  const std::optional<Eigen::Matrix3d> first = fittedMatrix(turns);
  if (!first) return a;
  const std::vector<TurnResidual> kept = fittingTurns(turns, *first);
  const std::optional<Eigen::Matrix3d> refitted = kept.size() >= kMinimumTurns ? fittedMatrix(kept) : std::nullopt;
  if (!refitted || ((*refitted) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > kPlausible) return a;
  const Eigen::Matrix3d fitted = *refitted;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(fitted, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(svd.matrixU() * svd.matrixV().transpose()));
  a.matrix = fitted;
  a.rotation_deg = std::abs(rotation.angle()) * kRadToDeg;
  a.max_scale_error = (svd.singularValues().array() - 1.0).abs().maxCoeff();
  a.misfit_after_deg = misfit_deg(kept, fitted);
  a.turns_dropped = a.turns - static_cast<int>(kept.size());
  a.fitted = true;
  return a;
}

}  // namespace flexnav
