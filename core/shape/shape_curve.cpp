#include "core/shape/shape_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace flexnav {

namespace {

// A unit vector perpendicular to `t` in the plane of t and `toward` (any one when parallel).
Eigen::Vector3d perpendicularToward(const Eigen::Vector3d& t, const Eigen::Vector3d& toward) {
  Eigen::Vector3d b = toward - t.dot(toward) * t;
  if (b.norm() < 1e-12) b = t.unitOrthogonal();
  return b.normalized();
}

}  // namespace

ShapeCurve::ShapeCurve(const Eigen::Vector3d& start_mm, std::vector<TangentKnot> knots, SegmentShape shape)
    : knots_(std::move(knots)), shape_(shape) {
  if (knots_.empty()) throw std::invalid_argument("a shape needs at least one tangent");
  for (size_t k = 1; k < knots_.size(); ++k)
    if (!(knots_[k].arc_mm > knots_[k - 1].arc_mm)) throw std::invalid_argument("shape knots must be sorted by arc");
  for (auto& knot : knots_) knot.tangent.normalize();
  positions_mm_.push_back(start_mm + knots_[0].arc_mm * knots_[0].tangent);
  for (size_t k = 0; k + 1 < knots_.size(); ++k)
    positions_mm_.push_back(positions_mm_[k] + walk(k, knots_[k + 1].arc_mm - knots_[k].arc_mm).first);
}

size_t ShapeCurve::segmentAt(double arc_mm) const {
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), arc_mm,
                                      [](double a, const TangentKnot& k) { return a < k.arc_mm; });
  return after == knots_.begin() ? 0 : static_cast<size_t>(after - knots_.begin()) - 1;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> ShapeCurve::walk(size_t k, double along_mm) const {
  const Eigen::Vector3d& t0 = knots_[k].tangent;
  if (shape_ == SegmentShape::kStraight || k + 1 == knots_.size() || along_mm <= 0.0)
    return {along_mm * t0, t0};
  const Eigen::Vector3d& t1 = knots_[k + 1].tangent;
  const double length = knots_[k + 1].arc_mm - knots_[k].arc_mm;
  const double turn = std::atan2(t0.cross(t1).norm(), t0.dot(t1));
  const Eigen::Vector3d b = perpendicularToward(t0, t1);
  const double phi = turn * along_mm / length;
  // d = u (sin(phi)/phi t0 + (1 - cos(phi))/phi b): the circle of the arc, well-defined as phi -> 0.
  const double sinc = std::abs(phi) < 1e-6 ? 1.0 - phi * phi / 6.0 : std::sin(phi) / phi;
  const double cosc = std::abs(phi) < 1e-6 ? phi / 2.0 : (1.0 - std::cos(phi)) / phi;
  return {along_mm * (sinc * t0 + cosc * b), std::cos(phi) * t0 + std::sin(phi) * b};
}

Eigen::Vector3d ShapeCurve::positionAt(double arc_mm) const {
  if (arc_mm < knots_[0].arc_mm) return positions_mm_[0] - (knots_[0].arc_mm - arc_mm) * knots_[0].tangent;
  const size_t k = segmentAt(arc_mm);
  return positions_mm_[k] + walk(k, arc_mm - knots_[k].arc_mm).first;
}

Eigen::Vector3d ShapeCurve::tangentAt(double arc_mm) const {
  if (arc_mm < knots_[0].arc_mm) return knots_[0].tangent;
  const size_t k = segmentAt(arc_mm);
  return walk(k, arc_mm - knots_[k].arc_mm).second;
}

Eigen::Vector3d transportNormal(const Eigen::Vector3d& normal, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  const Eigen::Vector3d moved = Eigen::Quaterniond::FromTwoVectors(from, to) * normal;
  return perpendicularToward(to, moved);
}

std::vector<double> sampleArcs(double length_mm, double step_mm) {
  if (!(step_mm > 0.0) || !(length_mm > 0.0)) throw std::invalid_argument("shape step and length must be positive");
  std::vector<double> arcs;
  for (int j = 0;; ++j) {
    arcs.push_back(j * step_mm > length_mm - 1e-6 * step_mm ? length_mm : j * step_mm);
    if (arcs.back() >= length_mm) return arcs;
  }
}

std::vector<CentrelineSample> framedSamples(const std::vector<double>& arcs_mm, const std::vector<Eigen::Vector3d>& positions_mm,
                                            const std::vector<Eigen::Vector3d>& tangents, const Eigen::Vector3d& start_normal) {
  std::vector<CentrelineSample> samples(arcs_mm.size());
  Eigen::Vector3d normal;
  for (size_t j = 0; j < samples.size(); ++j) {
    const Eigen::Vector3d& t = tangents[j];
    normal = j == 0 ? perpendicularToward(t, start_normal) : transportNormal(normal, tangents[j - 1], t);
    samples[j].arc_mm = arcs_mm[j];
    samples[j].position_mm = positions_mm[j];
    samples[j].frame << t, normal, t.cross(normal);
  }
  return samples;
}

std::vector<CentrelineSample> ShapeCurve::sample(double length_mm, double step_mm,
                                                 const Eigen::Vector3d& start_normal) const {
  return sampleAt(sampleArcs(length_mm, step_mm), start_normal);
}

std::vector<CentrelineSample> ShapeCurve::sampleAt(const std::vector<double>& arcs,
                                                   const Eigen::Vector3d& start_normal) const {
  std::vector<Eigen::Vector3d> positions, tangents;
  for (double arc : arcs) {
    if (arc < knots_[0].arc_mm) {
      positions.push_back(positionAt(arc));
      tangents.push_back(knots_[0].tangent);
      continue;
    }
    const size_t k = segmentAt(arc);
    const auto [displacement, tangent] = walk(k, arc - knots_[k].arc_mm);
    positions.push_back(positions_mm_[k] + displacement);
    tangents.push_back(tangent);
  }
  return framedSamples(arcs, positions, tangents, start_normal);
}

}  // namespace flexnav
