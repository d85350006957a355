#pragma once
// From a recorded IMU chain to the instrument's shape over time: every sensor's orientation
// (core/chain_orientation.h), the cradle reference taken at the end of the still start
// (core/cradle_reference.h), the path memory (core/path_memory.h), and one shape every `every_s`
// (core/shape.h); or, for the paper's
// method, every sensor's trajectory (eqs. 2-9) joined by a spline.
#include <functional>
#include <map>
#include <vector>

#include "core/chain_orientation.h"
#include "core/path_memory.h"
#include "core/pose_track.h"
#include "core/shape.h"

namespace flexnav {

struct ShapePipelineSettings {
  ShapeMethod method = ShapeMethod::kSmooth;
  ShapeSettings shape;
  ChainOrientationSettings orientation;
  double every_s = 0.1;
  // The instrument rests straight in its cradle (at instrument.base) for this long at the start.
  // 0: no cradle reference (orientations are used as the AHRS gives them).
  double cradle_s = 3.0;
  // `smooth` only: fill the gaps between sensors from where the shaft has been (core/path_memory.h);
  // the insertion depth is the base's travel along its own axis since the cradle.
  bool path_memory = true;
  PathMemorySettings memory;
};

struct TimedShape {
  double t_s = 0.0;
  InstrumentShape shape;
};

/// `samples` are calibrated (m/s^2, rad/s, uT), per sensor id, with the same sample times for
/// every sensor of `instrument`. `base` is arc 0's tracked pose; empty: fixed at instrument.base.
/// Shapes start at the cradle reference (or the first sample without one). Throws
/// std::invalid_argument for a missing sensor, unequal sample times, or no rest in the cradle.
std::vector<TimedShape> reconstructShapes(const InstrumentConfig& instrument,
                                          const std::map<int, std::vector<ImuSample>>& samples,
                                          const PoseTrack& base, const ShapePipelineSettings& settings,
                                          const std::function<void(double)>& progress = {});

}  // namespace flexnav
