#include "core/shape/shape_reconstructor.h"

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace flexnav {

ShapeMethod parseShapeMethod(const std::string& name) {
  if (name == "paper") return ShapeMethod::kPaper;
  if (name == "links") return ShapeMethod::kLinks;
  if (name == "arcs") return ShapeMethod::kArcs;
  if (name == "smooth") return ShapeMethod::kSmooth;
  throw std::invalid_argument("unknown shape method '" + name + "' (choose paper, links, arcs or smooth)");
}

std::string shapeMethodName(ShapeMethod method) {
  switch (method) {
    case ShapeMethod::kPaper: return "paper";
    case ShapeMethod::kLinks: return "links";
    case ShapeMethod::kArcs: return "arcs";
    case ShapeMethod::kSmooth: return "smooth";
  }
  return "?";
}

namespace {

constexpr double kKnotBytes = 256.0;  // a knot's row of the smoother's banded normal matrix, its factor and solution

double centrelinePoints(const InstrumentConfig& instrument, const ShapeSettings& settings) {
  return std::floor(instrument.length_mm / settings.step_mm) + 2.0;
}

}  // namespace

double shapeBytes(const InstrumentConfig& instrument, const ShapeSettings& settings) {
  const double knots = std::floor(instrument.length_mm / settings.smoother.knot_spacing_mm) + 2.0;
  const double per_sensor = sizeof(SensorMount) + sizeof(Eigen::Vector3d) + 2.0 * sizeof(Eigen::Quaterniond);
  return centrelinePoints(instrument, settings) * (sizeof(CentrelineSample) + 2.0 * sizeof(double)) +
         knots * kKnotBytes + static_cast<double>(instrument.sensors.size()) * per_sensor;
}

void checkShapeBound(const InstrumentConfig& instrument, const ShapeSettings& settings) {
  std::ostringstream what;
  what.precision(4);
  what << "a shape of this instrument (" << instrument.length_mm << " mm at " << settings.step_mm << " mm steps: "
       << centrelinePoints(instrument, settings) << " points, " << instrument.sensors.size() << " sensors)";
  checkMemoryBound(what.str(), shapeBytes(instrument, settings), kShapeLimit_bytes);
}

ShapeReconstructor::ShapeReconstructor(const InstrumentConfig& instrument, ShapeMethod method,
                                       const ShapeSettings& settings)
    : instrument_(instrument), method_(method), settings_(settings), arcs_mm_(instrument.sensorArcs_mm()) {
  validateInstrument(instrument_);
  checkShapeBound(instrument_, settings_);
  if (method == ShapeMethod::kPaper)
    throw std::invalid_argument("the paper's shape comes from sensor trajectories, not one instant's orientations");
  if (method == ShapeMethod::kSmooth)
    smoother_ = std::make_unique<TangentSmoother>(arcs_mm_, instrument.length_mm, settings.smoother);
  centreline_arcs_mm_ = sampleArcs(instrument.length_mm, settings.step_mm);
  uncertainty_mm_ = shapeUncertainty_mm(arcs_mm_, centreline_arcs_mm_, settings.tangent_sigma_rad, settings.base_sigma_mm);
}

std::vector<TangentKnot> ShapeReconstructor::knots(const Eigen::Vector3d& base_tangent,
                                                   const std::vector<Eigen::Vector3d>& sensor_tangents,
                                                   const std::vector<WeightedTangent>& more) const {
  if (method_ == ShapeMethod::kSmooth) return smoother_->smooth(base_tangent, sensor_tangents, more);
  std::vector<TangentKnot> knots{{0.0, base_tangent}};
  for (size_t i = 0; i < arcs_mm_.size(); ++i) {
    // links: a sensor steers from half-way after its proximal neighbour (or the base).
    const double previous = i == 0 ? 0.0 : arcs_mm_[i - 1];
    const double arc = method_ == ShapeMethod::kLinks ? 0.5 * (previous + arcs_mm_[i]) : arcs_mm_[i];
    if (arc > knots.back().arc_mm) knots.push_back({arc, sensor_tangents[i]});
    else knots.back().tangent = sensor_tangents[i];  // a sensor at arc 0 replaces the base's tangent
  }
  return knots;
}

std::vector<Eigen::Vector3d> ShapeReconstructor::tangents(const std::vector<Eigen::Quaterniond>& sensor_to_world) const {
  if (sensor_to_world.size() != arcs_mm_.size())
    throw std::invalid_argument("one orientation per sensor is needed");
  std::vector<Eigen::Vector3d> t;
  for (size_t i = 0; i < arcs_mm_.size(); ++i) {
    const Eigen::Quaterniond segment_to_world = sensor_to_world[i] * instrument_.sensors[i].sensor_to_segment.conjugate();
    t.push_back(segment_to_world * Eigen::Vector3d::UnitX());
  }
  return t;
}

InstrumentShape ShapeReconstructor::reconstruct(const Pose& base, const std::vector<Eigen::Quaterniond>& sensor_to_world,
                                                const std::vector<WeightedTangent>& more) const {
  const Eigen::Vector3d base_tangent = base.orientation * Eigen::Vector3d::UnitX();
  const SegmentShape segment = method_ == ShapeMethod::kLinks ? SegmentShape::kStraight : SegmentShape::kCircularArc;
  const ShapeCurve curve(base.position_mm, knots(base_tangent, tangents(sensor_to_world), more), segment);

  InstrumentShape shape;
  shape.centreline = curve.sampleAt(centreline_arcs_mm_, base.orientation * Eigen::Vector3d::UnitY());
  for (size_t j = 0; j < shape.centreline.size(); ++j) shape.centreline[j].uncertainty_mm = uncertainty_mm_[j];
  for (double arc : arcs_mm_) shape.sensor_positions_mm.push_back(curve.positionAt(arc));
  return shape;
}

std::vector<double> shapeUncertainty_mm(const std::vector<double>& sensor_arcs_mm, const std::vector<double>& at_arcs_mm,
                                        double tangent_sigma_rad, double base_sigma_mm) {
  return shapeUncertainty_mm(sensor_arcs_mm, at_arcs_mm, std::vector<double>(sensor_arcs_mm.size(), tangent_sigma_rad),
                             base_sigma_mm);
}

std::vector<double> shapeUncertainty_mm(const std::vector<double>& sensor_arcs_mm, const std::vector<double>& at_arcs_mm,
                                        const std::vector<double>& tangent_sigmas_rad, double base_sigma_mm) {
  std::vector<double> sigma;
  for (double s : at_arcs_mm) {
    double variance = base_sigma_mm * base_sigma_mm;
    for (size_t i = 0; i < sensor_arcs_mm.size(); ++i) {
      // Sensor i steers from half-way to its proximal neighbour (sensor 0: from the base) to half-way
      // to its distal one; conservative near the base, whose tangent is known better.
      const double from = i == 0 ? 0.0 : 0.5 * (sensor_arcs_mm[i - 1] + sensor_arcs_mm[i]);
      const double to = i + 1 == sensor_arcs_mm.size() ? 1e300 : 0.5 * (sensor_arcs_mm[i] + sensor_arcs_mm[i + 1]);
      const double lever = std::max(0.0, std::min(s, to) - from);
      variance += std::pow(lever * tangent_sigmas_rad[i], 2);
    }
    sigma.push_back(std::sqrt(variance));
  }
  return sigma;
}

}  // namespace flexnav
