#pragma once
// Follow-the-leader insertion: every point of the shaft lies on one path; the tip advances along
// it by the insertion depth. Proximal of the path start the shaft continues straight (outside
// the patient, toward the operator).
#include "core/geometry/curvature_curve.h"
#include "core/sim/instrument_motion.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

/// The shaft's frames at `arcs_mm` with its tip `tip_depth_mm` along `path` (follow-the-leader).
std::vector<Pose> followTheLeaderFrames(const CurvatureCurve& path, double instrument_length_mm, double tip_depth_mm,
                                        const std::vector<double>& arcs_mm);

class FollowTheLeaderMotion : public InstrumentMotion {
 public:
  /// `tip_depth_mm`: the tip's arc along `path` over time (0 = tip at the path start).
  FollowTheLeaderMotion(CurvatureCurve path, double instrument_length_mm, MotionProfile tip_depth_mm);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return tip_depth_.duration_s(); }
  bool isStill(double t_s) const override { return tip_depth_.isStill(t_s); }
  const CurvatureCurve& path() const { return path_; }

  /// The demo's insertion: a still start, then push / pause / pull-back cycles that bring the
  /// tip to `final_depth_mm` by `duration_s`, and a still end.
  static MotionProfile insertionCycles(double final_depth_mm, double duration_s,
                                       double still_start_s = 3.0, double still_end_s = 2.0);

 private:
  CurvatureCurve path_;
  double length_mm_;
  MotionProfile tip_depth_;
};

}  // namespace flexnav
