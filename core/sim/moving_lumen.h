#pragma once
// The anatomy moving with a forming loop: each point of an organ mesh (the colon's wall) goes with
// the lumen nearest to it, as the path lay before the loop, so the drawn colon bulges where the
// simulated shaft pushes it and the scope stays inside it.
#include <vector>

#include <Eigen/Core>

#include "core/sim/loop_forming_insertion.h"

namespace flexnav {

class MovingLumen {
 public:
  /// `rest_points`: the mesh as imaged (the path's frame). Points nearer to the path outside the
  /// loop's stretch than inside it never move. The loop must outlive this.
  MovingLumen(const LoopFormingInsertionMotion& loop, std::vector<Eigen::Vector3f> rest_points);

  /// Every point at time t (the rest points before the loop starts).
  std::vector<Eigen::Vector3f> pointsAt(double t_s) const;
  /// How many points lie along the stretch that bulges.
  size_t movingPoints() const { return moving_.size(); }

 private:
  struct MovingPoint {
    size_t index;
    double path_arc_mm;  // of the nearest point of the path as it lay first
  };
  const LoopFormingInsertionMotion& loop_;
  std::vector<Eigen::Vector3f> rest_;
  std::vector<MovingPoint> moving_;
};

}  // namespace flexnav
