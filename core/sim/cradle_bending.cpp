#include "core/sim/cradle_bending.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "core/common/units.h"
#include "core/geometry/curvature_curve.h"

namespace flexnav {

namespace {
constexpr double kKnotSpacing_mm = 2.0;
constexpr double kStillStart_s = 3.0;
constexpr double kBend_s = 2.0;
constexpr double kHold_s = 1.5;
}  // namespace

CradleBendingMotion::CradleBendingMotion(const Pose& base, double length_mm, double duration_s,
                                         double max_curvature_per_mm, std::uint64_t seed)
    : base_(base), length_mm_(length_mm) {
  std::mt19937_64 rng(seed);
  // |w|^2 = (a^2 + b^2)(m1^2 + m2^2) <= 2 A^2 * 1.6, so A = max / 2.2 keeps |w| below max.
  std::uniform_real_distribution<double> amplitude(-max_curvature_per_mm / 2.2,
                                                   max_curvature_per_mm / 2.2);
  amplitude_n1_.hold(kStillStart_s);
  amplitude_n2_.hold(kStillStart_s);
  double a = 0.0, b = 0.0;
  while (amplitude_n1_.duration_s() + 2 * (kBend_s + kHold_s) <= duration_s) {
    const double next_a = amplitude(rng), next_b = amplitude(rng);
    amplitude_n1_.move(next_a - a, kBend_s).hold(kHold_s);
    amplitude_n2_.move(next_b - b, kBend_s).hold(kHold_s);
    a = next_a;
    b = next_b;
  }
  amplitude_n1_.move(-a, kBend_s);  // back to straight, then still to the end
  amplitude_n2_.move(-b, kBend_s);
  const double rest = std::max(0.0, duration_s - amplitude_n1_.duration_s());
  amplitude_n1_.hold(rest);
  amplitude_n2_.hold(rest);
}

bool CradleBendingMotion::isStill(double t_s) const {
  return amplitude_n1_.isStill(t_s) && amplitude_n2_.isStill(t_s);
}

std::vector<Pose> CradleBendingMotion::segmentFrames(double t_s,
                                                     const std::vector<double>& arcs_mm) const {
  const double a = amplitude_n1_.valueAt(t_s);
  const double b = amplitude_n2_.valueAt(t_s);
  const int knots = static_cast<int>(std::ceil(length_mm_ / kKnotSpacing_mm)) + 1;
  const double spacing = length_mm_ / (knots - 1);
  std::vector<Eigen::Vector2d> curvature(knots);
  for (int k = 0; k < knots; ++k) {
    const double s = k * spacing / length_mm_;
    const double mode1 = std::sin(kPi * s), mode2 = std::sin(2.0 * kPi * s);
    curvature[k] = {a * mode1 + b * mode2, b * mode1 - a * mode2};
  }
  const CurvatureCurve shape(base_, spacing, std::move(curvature));
  std::vector<Pose> frames;
  frames.reserve(arcs_mm.size());
  for (double arc : arcs_mm) frames.push_back(shape.frameAt(arc));
  return frames;
}

}  // namespace flexnav
