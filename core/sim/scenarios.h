#pragma once
// The simulator's standard scenarios, built from an instrument and (for insertion) a planned path.
#include <cstdint>
#include <memory>

#include "core/common/instrument.h"
#include "core/geometry/path_smoothing.h"
#include "core/sim/calibration_tumble.h"
#include "core/sim/cradle_bending.h"
#include "core/sim/deforming_insertion.h"
#include "core/sim/follow_the_leader.h"
#include "core/sim/loop_forming_insertion.h"

namespace flexnav {

struct InsertionScenario {
  FollowablePath path;  // the midline as the instrument can follow it (copied into the motion)
  std::unique_ptr<FollowTheLeaderMotion> motion;
  double final_tip_depth_mm = 0.0;
};

/// `midline` turned rigidly about its first point so that its lead (the direction from the first
/// point to the one `lead_mm` along) is `pitch_deg` from horizontal (negative: downwards), its
/// heading kept: the same anatomy with the patient lying otherwise, the scope entering steeply.
/// Throws std::invalid_argument for a lead that is vertical or a pitch outside [-89, 89].
Polyline withEntryPitch(const Polyline& midline, double pitch_deg, double lead_mm = 50.0);

/// Follow-the-leader insertion along `midline` (smoothed to `min_bend_radius_mm`), the tip
/// starting at the path's first point and reaching as deep as path and instrument allow.
InsertionScenario makeInsertionScenario(const Polyline& midline, const InstrumentConfig& instrument,
                                        double duration_s, double min_bend_radius_mm);

/// The same insertion (its fitted path and depth) along a path that bends further during the
/// procedure (a loop pushing it).
std::unique_ptr<DeformingInsertionMotion> makeDeformingInsertionScenario(const InsertionScenario& insertion,
                                                                         const InstrumentConfig& instrument,
                                                                         double duration_s,
                                                                         const PathDeformation& deformation);

/// The same insertion (its fitted path and the handle's pushes) while a loop forms in a stretch of
/// the path and relaxes part way.
std::unique_ptr<LoopFormingInsertionMotion> makeLoopFormingInsertionScenario(const InsertionScenario& insertion,
                                                                             const InstrumentConfig& instrument,
                                                                             double duration_s, const LoopFormation& loop);

/// The straight instrument in its cradle at `instrument.base`, bending with still periods.
std::unique_ptr<CradleBendingMotion> makeCradleScenario(const InstrumentConfig& instrument,
                                                        double duration_s,
                                                        double min_bend_radius_mm,
                                                        std::uint64_t seed);

/// The chain turned through many orientations about its middle (at the base's position plus half
/// the length along the base's x axis), for calibrating every sensor at once.
std::unique_ptr<CalibrationTumbleMotion> makeCalibrationScenario(const InstrumentConfig& instrument,
                                                                 double duration_s, std::uint64_t seed);

}  // namespace flexnav
