#pragma once
// A centreline built from unit tangents at knots along the arc, anchored at arc 0. Between two
// knots the curve is either straight (the first knot's tangent held) or the constant-curvature
// arc that turns from one knot's tangent to the next in their plane (rotation-minimising).
// Arc length is the instrument's own: the curve is inextensible by construction.
#include <vector>

#include <Eigen/Core>

namespace flexnav {

enum class SegmentShape { kStraight, kCircularArc };

struct TangentKnot {
  double arc_mm = 0.0;
  Eigen::Vector3d tangent{1, 0, 0};  // unit, world frame
};

struct CentrelineSample {
  double arc_mm = 0.0;
  Eigen::Vector3d position_mm{0, 0, 0};
  // Columns: tangent, normal, binormal; the normal is transported from the base without twist.
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  double uncertainty_mm = 0.0;  // 1-sigma position error the model expects here
};

class ShapeCurve {
 public:
  /// `knots` sorted by arc, the first at arc 0 where the curve starts at `start_mm`; past the
  /// last knot it goes straight on. Throws std::invalid_argument for no knots or unsorted arcs.
  ShapeCurve(const Eigen::Vector3d& start_mm, std::vector<TangentKnot> knots, SegmentShape shape);

  Eigen::Vector3d positionAt(double arc_mm) const;
  Eigen::Vector3d tangentAt(double arc_mm) const;

  /// Samples every `step_mm` from arc 0 to `length_mm` (the end included); frames start from
  /// `start_normal` (made perpendicular to the first tangent) and are parallel-transported.
  std::vector<CentrelineSample> sample(double length_mm, double step_mm,
                                       const Eigen::Vector3d& start_normal) const;
  /// The same at given arcs (increasing), e.g. sampleArcs() kept by a caller that samples often.
  std::vector<CentrelineSample> sampleAt(const std::vector<double>& arcs_mm, const Eigen::Vector3d& start_normal) const;

 private:
  size_t segmentAt(double arc_mm) const;
  // Displacement and tangent `along_mm` into the segment that starts at knot k.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> walk(size_t k, double along_mm) const;

  std::vector<TangentKnot> knots_;
  std::vector<Eigen::Vector3d> positions_mm_;  // at each knot
  SegmentShape shape_;
};

/// Arcs every `step_mm` from 0 to `length_mm`, the end included (the last step may be shorter).
std::vector<double> sampleArcs(double length_mm, double step_mm);

/// Samples at the given arcs, positions and tangents, with normals from `start_normal`
/// parallel-transported from one sample to the next.
std::vector<CentrelineSample> framedSamples(const std::vector<double>& arcs_mm, const std::vector<Eigen::Vector3d>& positions_mm,
                                            const std::vector<Eigen::Vector3d>& tangents, const Eigen::Vector3d& start_normal);

/// The rotation-free transport of `normal` from tangent `from` to tangent `to` (both unit).
Eigen::Vector3d transportNormal(const Eigen::Vector3d& normal, const Eigen::Vector3d& from,
                                const Eigen::Vector3d& to);

}  // namespace flexnav
