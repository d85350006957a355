#pragma once
// Turns a measured midline (e.g. the colon's, from CT) into a path a real instrument can follow.
// CT midlines fold into hairpins (flexures) far sharper than a colonoscope bends, and plain
// smoothing cannot remove a hairpin without flattening the whole path. So the tip is steered
// along the midline like a vehicle with a bounded turning rate (pure pursuit, Coulter 1992):
// curvature never exceeds 1/R and changes gradually, the path follows gentle stretches closely,
// and it swings wide of hairpins the way a stiff scope stretches a flexure. The steering writes
// the curve's own Bishop-curvature knots, so the curve is exactly the steered path.
#include "core/geometry/curvature_curve.h"
#include "core/geometry/polyline.h"

namespace flexnav {

struct FollowablePath {
  CurvatureCurve curve;             // starts at the midline's first point
  double min_bend_radius_mm = 0.0;  // 1 / the largest curvature of any knot
  double max_deviation_mm = 0.0;    // farthest knot from the midline
  double rms_deviation_mm = 0.0;

  Polyline knotPositions() const;
};

/// A path along `midline` whose bend radius is everywhere >= `min_bend_radius_mm`, with knots
/// every `spacing_mm`; the start frame's n2 axis is the direction closest to `up`.
/// Throws std::invalid_argument for a midline shorter than 10 spacings.
FollowablePath fitFollowablePath(const Polyline& midline, double min_bend_radius_mm,
                                 const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ(),
                                 double spacing_mm = 1.0);

/// Minimum bend radius of a uniformly spaced polyline, from turning angles averaged over
/// `window_mm` of arc.
double minBendRadius(const Polyline& uniform_points, double spacing_mm, double window_mm);

}  // namespace flexnav
