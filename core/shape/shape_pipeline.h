#pragma once
// From a recorded IMU chain to the instrument's shape over time: the samples fed to a
// ShapeTracker (core/shape/shape_tracker.h) one instant at a time; or, for the paper's
// method, every sensor's trajectory (eqs. 2-9) joined by a spline.
#include <functional>
#include <map>
#include <vector>

#include "core/common/pose_track.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

/// `samples` are calibrated (m/s^2, rad/s, uT), per sensor id, with the same sample times for
/// every sensor of `instrument`. `base` is arc 0's tracked pose; empty: fixed at instrument.base.
/// Shapes start at the cradle reference (or the first sample without one; the paper's method
/// starts at the first sample and has no uncertainty estimate: NaN). Throws
/// std::invalid_argument for a missing sensor, unequal or non-increasing sample times, a base
/// track on another clock, or no rest in the cradle (orientation methods).
std::vector<TimedShape> reconstructShapes(const InstrumentConfig& instrument,
                                          const std::map<int, std::vector<ImuSample>>& samples,
                                          const PoseTrack& base, const ShapePipelineSettings& settings,
                                          const std::function<void(double)>& progress = {});

struct ShapeRun {
  std::vector<TimedShape> shapes;
  // What each sensor's field did for its heading over the whole run (core/orientation/field_account.h),
  // instrument order; empty for the paper's method, which uses no magnetometer.
  std::vector<FieldAccount> field;
};

/// reconstructShapes, with the sensors' field accounts.
ShapeRun runShapes(const InstrumentConfig& instrument, const std::map<int, std::vector<ImuSample>>& samples,
                   const PoseTrack& base, const ShapePipelineSettings& settings,
                   const std::function<void(double)>& progress = {});

}  // namespace flexnav
