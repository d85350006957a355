#include "core/sim/loop_forming_insertion.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/units.h"

namespace flexnav {

namespace {

constexpr double kNodeSpacing_mm = 1.0;  // transport and arc-length table along the stretch

// The bump sin^4(pi u): zero with its first three derivatives at both ends, so the path stays C3.
double bump(double u) { return std::pow(std::sin(kPi * u), 4); }
double bumpSlope(double u) { return 4.0 * kPi * std::pow(std::sin(kPi * u), 3) * std::cos(kPi * u); }

Eigen::Vector3d tangentOf(const Pose& frame) { return frame.orientation * Eigen::Vector3d::UnitX(); }

Eigen::Vector3d sidewaysOf(const CurvatureCurve& path, double from_mm, double to_mm) {
  const Eigen::Vector3d start = path.frameAt(from_mm).position_mm;
  const Eigen::Vector3d chord = (path.frameAt(to_mm).position_mm - start).normalized();
  const Eigen::Vector3d middle = path.frameAt(0.5 * (from_mm + to_mm)).position_mm - start;
  Eigen::Vector3d out = middle - middle.dot(chord) * chord;  // the stretch's own bend, pushed further
  if (out.norm() < 1.0) out = chord.cross(Eigen::Vector3d::UnitZ());
  if (out.norm() < 1e-6) out = chord.cross(Eigen::Vector3d::UnitY());
  return out.normalized();
}

}  // namespace

LoopFormingInsertionMotion::LoopFormingInsertionMotion(CurvatureCurve path, double instrument_length_mm,
                                                       MotionProfile shaft_depth_mm, const LoopFormation& loop)
    : path_(std::move(path)), length_mm_(instrument_length_mm), shaft_depth_(std::move(shaft_depth_mm)), loop_(loop) {
  if (!(loop.from_mm >= 0.0 && loop.to_mm <= path_.length_mm() && loop.to_mm - loop.from_mm >= 20.0))
    throw std::invalid_argument("the loop's stretch must be at least 20 mm long and lie within the path (0 to " +
                                std::to_string(path_.length_mm()) + " mm)");
  if (!(loop.bulge_mm > 0.0 && loop.bulge_mm <= loop.to_mm - loop.from_mm))
    throw std::invalid_argument("the loop's bulge must be positive and at most its stretch's length");
  if (!(loop.start_s >= 0.0 && loop.peak_s > loop.start_s && loop.relaxed_s > loop.peak_s))
    throw std::invalid_argument("the loop needs start < peak < relaxed times");
  if (!(loop.relaxed_fraction >= 0.0 && loop.relaxed_fraction <= 1.0))
    throw std::invalid_argument("the loop's relaxed fraction must be within [0, 1]");
  sideways_ = sidewaysOf(path_, loop.from_mm, loop.to_mm);
}

double LoopFormingInsertionMotion::bulge_mm(double t_s) const {
  const LoopFormation& l = loop_;
  if (t_s <= l.peak_s) return l.bulge_mm * minimumJerk((t_s - l.start_s) / (l.peak_s - l.start_s));
  return l.bulge_mm * (1.0 - (1.0 - l.relaxed_fraction) * minimumJerk((t_s - l.peak_s) / (l.relaxed_s - l.peak_s)));
}

Eigen::Isometry3d LoopFormingInsertionMotion::lumenMotion(double t_s, double original_arc_mm) const {
  const double u = (original_arc_mm - loop_.from_mm) / (loop_.to_mm - loop_.from_mm);
  const double bulge = bulge_mm(t_s);
  if (u <= 0.0 || u >= 1.0 || bulge == 0.0) return Eigen::Isometry3d::Identity();
  const Pose before = path_.frameAt(original_arc_mm);
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(tangentOf(before), tangentAt(original_arc_mm, bulge));
  return Eigen::Translation3d(before.position_mm + bulge * bump(u) * sideways_) * turn * Eigen::Translation3d(-before.position_mm);
}

bool LoopFormingInsertionMotion::isStill(double t_s) const {
  return shaft_depth_.isStill(t_s) && bulge_mm(t_s) == bulge_mm(t_s - 0.01);
}

// Unnormalised: its length is how much longer the current path is there, per mm of the old one.
Eigen::Vector3d LoopFormingInsertionMotion::tangentAt(double original_mm, double bulge) const {
  const double width = loop_.to_mm - loop_.from_mm;
  const double u = (original_mm - loop_.from_mm) / width;
  return tangentOf(path_.frameAt(original_mm)) + bulge * bumpSlope(u) / width * sideways_;
}

LoopFormingInsertionMotion::CurrentPath LoopFormingInsertionMotion::currentPath(double t_s) const {
  CurrentPath path;
  path.bulge_mm = bulge_mm(t_s);
  const double width = loop_.to_mm - loop_.from_mm;
  const size_t nodes = static_cast<size_t>(std::ceil(width / kNodeSpacing_mm)) + 1;
  const double h = width / (nodes - 1);
  path.arc_mm.assign(nodes, 0.0);
  path.speed.resize(nodes);
  path.tangents.resize(nodes);
  path.frames.resize(nodes);
  Eigen::Vector3d previous = tangentAt(loop_.from_mm, path.bulge_mm);
  path.tangents[0] = previous;
  path.speed[0] = previous.norm();
  path.frames[0] = path_.frameAt(loop_.from_mm).orientation;
  for (size_t k = 1; k < nodes; ++k) {
    const double s = loop_.from_mm + k * h;
    const Eigen::Vector3d tangent = tangentAt(s, path.bulge_mm);
    path.tangents[k] = tangent;
    path.speed[k] = tangent.norm();
    const double middle = tangentAt(s - 0.5 * h, path.bulge_mm).norm();
    path.arc_mm[k] = path.arc_mm[k - 1] + h / 6.0 * (path.speed[k - 1] + 4.0 * middle + path.speed[k]);  // Simpson
    path.frames[k] = (Eigen::Quaterniond::FromTwoVectors(previous, tangent) * path.frames[k - 1]).normalized();
    previous = tangent;
  }
  path.distal_roll = (path_.frameAt(loop_.to_mm).orientation.conjugate() * path.frames.back()).normalized();
  return path;
}

// The old arc at `stretch_arc_mm` of current arc into the stretch: the inverse of the arc table,
// cubic (Hermite, with the speeds as slopes) between nodes so that sensors move smoothly.
double LoopFormingInsertionMotion::originalArc(const CurrentPath& path, double stretch_arc_mm, size_t& node) const {
  const std::vector<double>& arc = path.arc_mm;
  node = std::min<size_t>(std::upper_bound(arc.begin(), arc.end(), stretch_arc_mm) - arc.begin(), arc.size() - 1) - 1;
  const double h = (loop_.to_mm - loop_.from_mm) / (arc.size() - 1);
  const double p0 = arc[node], p1 = arc[node + 1], m0 = path.speed[node] * h, m1 = path.speed[node + 1] * h;
  double u = std::clamp((stretch_arc_mm - p0) / (p1 - p0), 0.0, 1.0);
  for (int iteration = 0; iteration < 4; ++iteration) {
    const double u2 = u * u, u3 = u2 * u;
    const double value = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
    const double slope = (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
    u = std::clamp(u - (value - stretch_arc_mm) / slope, 0.0, 1.0);
  }
  return loop_.from_mm + (node + u) * h;
}

Pose LoopFormingInsertionMotion::frameAt(const CurrentPath& path, double current_arc_mm) const {
  if (current_arc_mm <= loop_.from_mm) return path_.frameAt(current_arc_mm);
  const double beyond = current_arc_mm - loop_.from_mm - path.arc_mm.back();
  if (beyond >= 0.0) {
    Pose frame = path_.frameAt(loop_.to_mm + beyond);
    frame.orientation = (frame.orientation * path.distal_roll).normalized();
    return frame;
  }
  size_t node = 0;
  const double s = originalArc(path, current_arc_mm - loop_.from_mm, node);
  const double width = loop_.to_mm - loop_.from_mm;
  const Eigen::Vector3d tangent = tangentAt(s, path.bulge_mm);
  Pose frame = path_.frameAt(s);
  frame.position_mm += path.bulge_mm * bump((s - loop_.from_mm) / width) * sideways_;
  frame.orientation = (Eigen::Quaterniond::FromTwoVectors(path.tangents[node], tangent) * path.frames[node]).normalized();
  return frame;
}

std::vector<Pose> LoopFormingInsertionMotion::segmentFrames(double t_s, const std::vector<double>& arcs_mm) const {
  const CurrentPath path = currentPath(t_s);
  const double tip = shaft_depth_.valueAt(t_s);
  std::vector<Pose> frames;
  frames.reserve(arcs_mm.size());
  for (double arc : arcs_mm) frames.push_back(frameAt(path, tip - (length_mm_ - arc)));
  return frames;
}

double LoopFormingInsertionMotion::extraLength_mm(double t_s) const { return extraLength_mm(currentPath(t_s)); }

std::vector<double> LoopFormingInsertionMotion::pathArcsBefore_mm(double t_s, const std::vector<double>& current_arcs_mm) const {
  const CurrentPath path = currentPath(t_s);
  std::vector<double> before;
  for (double current : current_arcs_mm) {
    const double into = current - loop_.from_mm;
    size_t node = 0;
    if (into <= 0.0) before.push_back(current);
    else if (into >= path.arc_mm.back()) before.push_back(current - extraLength_mm(path));
    else before.push_back(originalArc(path, into, node));
  }
  return before;
}

double LoopFormingInsertionMotion::tipLag_mm(double t_s) const {
  const double start = loop_.start_s;
  if (t_s <= start) return 0.0;
  return (shaftDepth_mm(t_s) - shaftDepth_mm(start)) - (tipPathArc_mm(t_s) - tipPathArc_mm(start));
}

LoopTruth loopTruthOf(const LoopFormingInsertionMotion& motion) {
  return {motion.loop().start_s, [&motion](double t_s) { return motion.tipLag_mm(t_s); }};
}

}  // namespace flexnav
