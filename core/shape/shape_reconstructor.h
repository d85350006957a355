#pragma once
// The instrument's whole shape at one instant, from each sensor's orientation, its arc position
// and mounting, anchored at the pose of arc 0 (the cradle, or the tracked entry point):
//   links   each sensor's tangent held over its own stretch of shaft (half-way to each neighbour)
//   arcs    a constant-curvature arc from one sensor's tangent to the next
//   smooth  one tangent field fitted to all sensors at once (core/shape/tangent_smoother.h), the default
// The paper's own method (sensor trajectories joined by a spline) is core/shape/shape_paper.h.
#include <memory>
#include <string>
#include <vector>

#include "core/common/instrument.h"
#include "core/common/memory_bound.h"
#include "core/shape/shape_curve.h"
#include "core/shape/tangent_smoother.h"

namespace flexnav {

enum class ShapeMethod { kPaper, kLinks, kArcs, kSmooth };

/// "paper", "links", "arcs", "smooth"; throws std::invalid_argument naming the choices.
ShapeMethod parseShapeMethod(const std::string& name);
std::string shapeMethodName(ShapeMethod method);

struct ShapeSettings {
  double step_mm = 10.0;               // centreline sampling
  TangentSmootherSettings smoother;
  // For the uncertainty estimate: one sensor's tangent error (rad) and the base's position error.
  double tangent_sigma_rad = 0.01;
  double base_sigma_mm = 0.2;
};

struct InstrumentShape {
  std::vector<CentrelineSample> centreline;     // every step from arc 0 to the tip
  std::vector<Eigen::Vector3d> sensor_positions_mm;
};

// A run holds its shapes or sends them by the thousand (a second of live view at 100 Hz, a minute
// of replay at 10 Hz), so one shape gets a thousandth of the run's memory: 4 MB, some 30,000
// centreline points, 200 times a 1.7 m colonoscope's at 10 mm steps.
constexpr double kShapeLimit_bytes = kMemoryLimit_bytes / 1000.0;

/// One shape's memory, from the instrument alone: its centreline points (every step over the
/// length, with the arcs and uncertainties kept for them), the smooth method's knots, its sensors.
double shapeBytes(const InstrumentConfig& instrument, const ShapeSettings& settings);

/// Throws std::invalid_argument "a shape of this instrument (L mm at S mm steps: N points) needs
/// X, over the 4 MB limit" when shapeBytes() is over kShapeLimit_bytes.
void checkShapeBound(const InstrumentConfig& instrument, const ShapeSettings& settings);

class ShapeReconstructor {
 public:
  /// Orientation-based methods only (links, arcs, smooth); throws std::invalid_argument otherwise,
  /// and when one shape would be over its memory bound (checkShapeBound).
  ShapeReconstructor(const InstrumentConfig& instrument, ShapeMethod method, const ShapeSettings& settings = {});

  /// `sensor_to_world[i]` belongs to instrument.sensors[i]; `base` is arc 0's pose (x = tangent).
  /// `more`: tangents at other arcs (the path memory), used by `smooth` only.
  InstrumentShape reconstruct(const Pose& base, const std::vector<Eigen::Quaterniond>& sensor_to_world,
                              const std::vector<WeightedTangent>& more = {}) const;

  /// Each sensor's shaft tangent (world frame): its orientation with the mounting taken out.
  std::vector<Eigen::Vector3d> tangents(const std::vector<Eigen::Quaterniond>& sensor_to_world) const;

 private:
  std::vector<TangentKnot> knots(const Eigen::Vector3d& base_tangent, const std::vector<Eigen::Vector3d>& sensor_tangents,
                                 const std::vector<WeightedTangent>& more) const;

  InstrumentConfig instrument_;
  ShapeMethod method_;
  ShapeSettings settings_;
  std::vector<double> arcs_mm_;
  std::unique_ptr<TangentSmoother> smoother_;
  std::vector<double> centreline_arcs_mm_;  // every step from 0 to the tip
  std::vector<double> uncertainty_mm_;      // at those arcs: depends on the geometry only
};

/// The expected 1-sigma position error along the arc: the base's error plus each sensor's
/// tangent error acting, independently, over the stretch of shaft it steers (a random walk).
std::vector<double> shapeUncertainty_mm(const std::vector<double>& sensor_arcs_mm, const std::vector<double>& at_arcs_mm,
                                        double tangent_sigma_rad, double base_sigma_mm);
/// The same with each sensor's own tangent error (rad).
std::vector<double> shapeUncertainty_mm(const std::vector<double>& sensor_arcs_mm, const std::vector<double>& at_arcs_mm,
                                        const std::vector<double>& tangent_sigmas_rad, double base_sigma_mm);

}  // namespace flexnav
