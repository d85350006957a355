#pragma once
// Follow-the-leader insertion while a loop forms: a stretch of the mobile colon is pushed
// sideways (a smooth bump, its ends and everything distal staying put, as the sigmoid bulges
// while the descending colon is fixed), then relaxes part way. The shaft is inextensible and
// lies in the lumen as it is now: the path is longer by the bulge, so the shaft's tip, beyond
// it, stops or even retracts while the handle goes in (paradoxical motion). Each cross-section's
// frame is carried along the current path from the entry without twist (a torsion-free shaft).
#include <vector>

#include <Eigen/Geometry>

#include "core/geometry/curvature_curve.h"
#include "core/shape/forming_loop_events.h"
#include "core/sim/instrument_motion.h"
#include "core/sim/motion_profile.h"

namespace flexnav {

struct LoopFormation {
  double from_mm = 0.0, to_mm = 0.0;  // path arc of the stretch that bulges (as it lay at first)
  double bulge_mm = 0.0;              // sideways displacement of the stretch's middle at the peak
  double start_s = 0.0, peak_s = 0.0; // the loop grows between these (minimum jerk)
  double relaxed_s = 0.0;             // by then the bulge is back to `relaxed_fraction` of its peak
  double relaxed_fraction = 0.5;
};

class LoopFormingInsertionMotion : public InstrumentMotion {
 public:
  /// `shaft_depth_mm`: how far the handle has pushed the shaft in over time (0 = tip at the path
  /// start). Throws std::invalid_argument for a stretch outside the path or times out of order.
  LoopFormingInsertionMotion(CurvatureCurve path, double instrument_length_mm, MotionProfile shaft_depth_mm,
                             const LoopFormation& loop);

  std::vector<Pose> segmentFrames(double t_s, const std::vector<double>& arcs_mm) const override;
  double duration_s() const override { return shaft_depth_.duration_s(); }
  bool isStill(double t_s) const override;

  const LoopFormation& loop() const { return loop_; }
  /// The path as it lay before the loop (the anatomy's midline).
  const CurvatureCurve& path() const { return path_; }
  /// How the lumen's cross-section at `original_arc_mm` along the path as it lay first has moved by
  /// time t: pushed sideways with the path and turned as its tangent turned (identity outside the stretch).
  Eigen::Isometry3d lumenMotion(double t_s, double original_arc_mm) const;
  /// The bulge's sideways displacement at time t (mm).
  double bulge_mm(double t_s) const;
  /// How much longer the path is at time t than before the loop: beyond the loop, the tip is that
  /// much less deep along the colon than the shaft is inserted.
  double extraLength_mm(double t_s) const;
  /// The place along the path as it lay before the loop (the anatomy's arc) of the point
  /// `current_arc_mm` along the path as it is at time t.
  double pathArcBefore_mm(double t_s, double current_arc_mm) const {
    return pathArcsBefore_mm(t_s, {current_arc_mm}).front();
  }
  std::vector<double> pathArcsBefore_mm(double t_s, const std::vector<double>& current_arcs_mm) const;
  /// The tip's place along the path as it lay before the loop.
  double tipPathArc_mm(double t_s) const { return pathArcBefore_mm(t_s, shaftDepth_mm(t_s)); }
  /// How far the tip has lagged the handle since the loop started: the shaft pushed in since then
  /// less the tip's advance along the colon (the paradoxical-motion figure).
  double tipLag_mm(double t_s) const;
  /// The handle's push: the shaft's insertion depth at time t.
  double shaftDepth_mm(double t_s) const { return shaft_depth_.valueAt(t_s); }

 private:
  struct CurrentPath {
    double bulge_mm = 0.0;
    std::vector<double> arc_mm;                // current arc from the stretch's start at each node
    std::vector<double> speed;                 // d(current arc) / d(arc before) at each node
    std::vector<Eigen::Vector3d> tangents;     // unnormalised tangents at the nodes
    std::vector<Eigen::Quaterniond> frames;    // transported frames at the nodes
    Eigen::Quaterniond distal_roll;            // what the transport turned frames beyond the stretch by
  };
  CurrentPath currentPath(double t_s) const;
  double extraLength_mm(const CurrentPath& path) const { return path.arc_mm.back() - (loop_.to_mm - loop_.from_mm); }
  double originalArc(const CurrentPath& path, double stretch_arc_mm, size_t& node) const;
  Eigen::Vector3d tangentAt(double original_mm, double bulge_mm) const;
  Pose frameAt(const CurrentPath& path, double current_arc_mm) const;

  CurvatureCurve path_;
  double length_mm_;
  MotionProfile shaft_depth_;
  LoopFormation loop_;
  Eigen::Vector3d sideways_;  // unit direction the stretch bulges in
};

/// The loop's truth, to judge the loops a run reports (core/shape/forming_loop_events.h); `motion`
/// must outlive it.
LoopTruth loopTruthOf(const LoopFormingInsertionMotion& motion);

}  // namespace flexnav
