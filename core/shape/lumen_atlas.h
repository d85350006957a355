#pragma once
// The lumen as the shaft first found it: each place along the path (path arc, as the path memory
// indexes it, less the slip) keeps the tangent of the first sensor that passed it, averaged over
// its first second, and is never overwritten by later passes. The path memory follows what the
// sensors see now and forgets what no longer fits; the atlas stays, so that a sensor that
// slipped back along a lumen that did not move (beyond a loop) can be found in it again.
#include <map>
#include <vector>

#include "core/shape/tangent_smoother.h"

namespace flexnav {

class LumenAtlas {
 public:
  explicit LumenAtlas(double cell_mm = 5.0, double first_pass_s = 1.0) : cell_mm_(cell_mm), first_pass_s_(first_pass_s) {}

  /// Each sensor's tangent (world) at its place `path_arcs_mm[i]` at time t.
  void observe(double t_s, const std::vector<double>& path_arcs_mm, const std::vector<Eigen::Vector3d>& tangents);
  /// The first tangent found at `path_arc_mm` (interpolated between cells; zero where none was).
  Eigen::Vector3d at(double path_arc_mm) const;

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double first_s = 0.0;
  };
  double cell_mm_, first_pass_s_;
  std::map<long, Cell> cells_;
};

}  // namespace flexnav
