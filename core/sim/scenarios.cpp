#include "core/sim/scenarios.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"

namespace flexnav {

namespace {
constexpr double kPathEndMargin_mm = 20.0;     // stop short of the path's blind end
constexpr double kShaftOutside_mm = 150.0;     // keep some shaft outside for the operator's hand
}  // namespace

namespace {

double finalTipDepth_mm(const CurvatureCurve& path, const InstrumentConfig& instrument) {
  const double depth = std::min(path.length_mm() - kPathEndMargin_mm, instrument.length_mm - kShaftOutside_mm);
  if (depth <= 0.0) throw std::invalid_argument("path is too short to insert along");
  return depth;
}

}  // namespace

Polyline withEntryPitch(const Polyline& midline, double pitch_deg, double lead_mm) {
  if (!(std::abs(pitch_deg) <= 89.0)) throw std::invalid_argument("the entry pitch must be within +-89 deg");
  if (midline.size() < 2) throw std::invalid_argument("the path needs at least 2 points");
  const std::vector<double> arc = cumulativeArcLength(midline);
  const size_t lead_end = std::lower_bound(arc.begin(), arc.end(), std::min(lead_mm, arc.back())) - arc.begin();
  const Eigen::Vector3d lead = (midline[std::max<size_t>(lead_end, 1)] - midline.front()).normalized();
  const Eigen::Vector3d horizontal(lead.x(), lead.y(), 0.0);
  if (horizontal.norm() < 1e-6) throw std::invalid_argument("the path's lead is vertical: no heading to keep");
  const Eigen::Vector3d axis = horizontal.normalized().cross(Eigen::Vector3d::UnitZ());  // horizontal, across the lead
  const double now = std::asin(std::clamp(lead.z(), -1.0, 1.0));
  const Eigen::AngleAxisd turn(pitch_deg * kDegToRad - now, axis);  // about h x up: positive raises the lead
  Polyline turned;
  for (const Eigen::Vector3d& p : midline) turned.push_back(midline.front() + turn * (p - midline.front()));
  return turned;
}

InsertionScenario makeInsertionScenario(const Polyline& midline, const InstrumentConfig& instrument,
                                        double duration_s, double min_bend_radius_mm) {
  InsertionScenario scenario{fitFollowablePath(midline, min_bend_radius_mm), nullptr, 0.0};
  CurvatureCurve curve = scenario.path.curve;
  scenario.final_tip_depth_mm = finalTipDepth_mm(curve, instrument);
  scenario.motion = std::make_unique<FollowTheLeaderMotion>(
      std::move(curve), instrument.length_mm,
      FollowTheLeaderMotion::insertionCycles(scenario.final_tip_depth_mm, duration_s));
  return scenario;
}

std::unique_ptr<DeformingInsertionMotion> makeDeformingInsertionScenario(const InsertionScenario& insertion,
                                                                         const InstrumentConfig& instrument,
                                                                         double duration_s,
                                                                         const PathDeformation& deformation) {
  return std::make_unique<DeformingInsertionMotion>(
      insertion.path.curve, instrument.length_mm,
      FollowTheLeaderMotion::insertionCycles(insertion.final_tip_depth_mm, duration_s), deformation);
}

std::unique_ptr<LoopFormingInsertionMotion> makeLoopFormingInsertionScenario(const InsertionScenario& insertion,
                                                                             const InstrumentConfig& instrument,
                                                                             double duration_s, const LoopFormation& loop) {
  return std::make_unique<LoopFormingInsertionMotion>(
      insertion.path.curve, instrument.length_mm,
      FollowTheLeaderMotion::insertionCycles(insertion.final_tip_depth_mm, duration_s), loop);
}

std::unique_ptr<CradleBendingMotion> makeCradleScenario(const InstrumentConfig& instrument,
                                                        double duration_s,
                                                        double min_bend_radius_mm,
                                                        std::uint64_t seed) {
  if (duration_s < 5.0) throw std::invalid_argument("cradle bending needs at least 5 s");
  return std::make_unique<CradleBendingMotion>(instrument.base, instrument.length_mm, duration_s,
                                               1.0 / min_bend_radius_mm, seed);
}

std::unique_ptr<CalibrationTumbleMotion> makeCalibrationScenario(const InstrumentConfig& instrument,
                                                                 double duration_s, std::uint64_t seed) {
  const Eigen::Vector3d centre = instrument.base.transformPoint({0.5 * instrument.length_mm, 0, 0});
  return std::make_unique<CalibrationTumbleMotion>(centre, instrument.length_mm, duration_s, seed);
}

}  // namespace flexnav
