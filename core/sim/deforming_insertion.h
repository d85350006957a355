#pragma once
// Follow-the-leader insertion along a path that bends further while the instrument is in it: over
// a stretch of path arc (a raised-cosine window) its curvature grows by `gain` between two times
// (minimum jerk), as when a loop of the shaft pushes the sigmoid. The shaft still follows the
// path, but where it has been is no longer where the path is: the case the shape's path memory
// has to notice.
#include <memory>

#include "core/geometry/curvature_curve.h"
#include "core/sim/instrument_motion.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

struct PathDeformation {
  double from_mm = 0.0, to_mm = 0.0;  // path arc of the stretch that bends further
  double gain = 0.0;                  // relative curvature added at the window's middle
  double start_s = 0.0, end_s = 0.0;  // when it happens
};

class DeformingInsertionMotion : public InstrumentMotion {
 public:
  DeformingInsertionMotion(const CurvatureCurve& path, double instrument_length_mm, MotionProfile tip_depth_mm,
                           const PathDeformation& deformation);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return tip_depth_.duration_s(); }
  bool isStill(double t_s) const override { return tip_depth_.isStill(t_s) && deformation(t_s) == lastDeformation(t_s); }

 private:
  double deformation(double t_s) const;      // 0 before, 1 after, minimum jerk between
  double lastDeformation(double t_s) const;  // the same a little earlier: still means unchanged
  CurvatureCurve pathAt(double fraction) const;

  std::vector<Eigen::Vector2d> curvature_;
  Pose start_;
  double knot_spacing_mm_;
  double length_mm_;
  MotionProfile tip_depth_;
  PathDeformation deformation_;
  CurvatureCurve before_, after_;  // the path is rebuilt only while it changes
};

}  // namespace flexnav
