#pragma once
// The path memory of the `smooth` shape. A colonoscope's shaft follows the lumen it is pushed
// through (follow-the-leader), so the tangent a sensor had at a place along the path is the
// tangent the shaft behind it has there later. Indexed by path arc (arc along the shaft plus the
// insertion depth), the memory keeps every sensor's tangent as it passed, fading with age, and
// so fills the gaps between the sensors. Where a sensor disagrees with what the memory holds at
// its place (a loop stretched the colon, the patient moved), the memory around it is forgotten.
#include <map>
#include <vector>

#include "core/shape/tangent_smoother.h"

namespace flexnav {

struct PathMemorySettings {
  double cell_mm = 5.0;       // path arc per memory cell
  double fade_s = 20.0;       // an observation's weight halves in 0.69 of this
  double forget_deg = 10.0;   // a sensor this far from the memory at its place: the path changed there
  double forget_mm = 25.0;    // how much path around it is forgotten then
  double weight = 1.0;        // a full cell counts as much as one sensor's tangent now
  double clear_of_sensors_mm = 3.0;  // the cell a sensor is in is left out: it measures there now
};

class PathMemory {
 public:
  explicit PathMemory(const PathMemorySettings& settings = {}) : settings_(settings) {}

  /// Tangents (unit, world) at shaft arcs `arcs_mm` at time t with the shaft `depth_mm` inserted.
  void observe(double t_s, double depth_mm, const std::vector<double>& arcs_mm, const std::vector<Eigen::Vector3d>& tangents);

  /// What the memory holds for shaft arcs 0..length at the current depth, weighted by age, away
  /// from the sensors at `sensor_arcs_mm` (there the sensor's tangent now is what counts).
  std::vector<WeightedTangent> along(double t_s, double depth_mm, double length_mm,
                                     const std::vector<double>& sensor_arcs_mm) const;

  size_t cells() const { return cells_.size(); }

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double weight = 0.0;
    double t_s = 0.0;
  };
  double fade(const Cell& cell, double t_s) const;
  Eigen::Vector3d heldAt(long key, double t_s, bool own_cell) const;
  void forgetAround(long key);

  PathMemorySettings settings_;
  std::map<long, Cell> cells_;
};

/// Two memories' tangents along the same shaft at the same depth (as along() gives them, sorted
/// by arc) as one: where both hold a cell, `first` counts with its weight and `second` tops it
/// up to `max_weight` (the mean of the two, weighted so).
std::vector<WeightedTangent> combineHeld(const std::vector<WeightedTangent>& first, const std::vector<WeightedTangent>& second,
                                         double max_weight);

}  // namespace flexnav
