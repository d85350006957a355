#pragma once
// A centreline at one instant, sampled along its arc: the simulator's truth, or a shape read back
// from its CSV, to compare reconstructions with.
#include <vector>

#include "core/common/samples.h"

namespace flexnav {

struct TruthCentreline {
  double t_s;
  std::vector<CentrelinePoint> points;  // by increasing arc_mm
};

}  // namespace flexnav
