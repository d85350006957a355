#pragma once
// Turns a measured midline (e.g. the colon's, from CT) into a path a real instrument can follow.
// CT midlines fold into hairpins (flexures) far sharper than a colonoscope bends, and plain
// smoothing cannot remove a hairpin without flattening the whole path. So the tip is steered
// along the midline like a vehicle with a bounded turning rate (pure pursuit, Coulter 1992):
// the path's curvature never exceeds 1/R, it follows gentle stretches closely, and it swings
// wide of hairpins the way a stiff scope stretches a flexure.
#include "core/curvature_curve.h"
#include "core/polyline.h"

namespace flexnav {

struct FollowablePath {
  Polyline points;                  // every `spacing_mm`, from the midline's first point
  double spacing_mm = 1.0;
  double min_bend_radius_mm = 0.0;  // reached, from the turn at each point
  double max_deviation_mm = 0.0;    // farthest fitted point from the midline's
  double rms_deviation_mm = 0.0;
};

/// A path along `midline` whose bend radius is everywhere >= `min_bend_radius_mm`.
/// Throws std::invalid_argument for a midline shorter than 10 spacings.
FollowablePath fitFollowablePath(const Polyline& midline, double min_bend_radius_mm,
                                 double spacing_mm = 1.0);

/// Minimum bend radius of a uniformly spaced polyline, from turning angles averaged over
/// `window_mm` of arc.
double minBendRadius(const Polyline& uniform_points, double spacing_mm, double window_mm);

/// The curve through uniformly spaced points as Bishop curvature knots, starting at the first
/// point; its initial normal n2 is the direction closest to `up` (world). `smoothing_mm`
/// (Gaussian sigma along the arc) makes curvature continuous at the scale a shaft bends.
CurvatureCurve curvatureCurveThrough(const Polyline& uniform_points, double spacing_mm,
                                     const Eigen::Vector3d& up, double smoothing_mm = 0.0);

}  // namespace flexnav
