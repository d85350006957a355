#pragma once
// The shape with hindsight, for recordings (a replay, a review after the procedure). The path
// memory (core/shape/path_memory.h) knows only where the shaft has been; the tip, pushed into lumen
// no sensor has seen, is extrapolated. A few seconds later the distal sensors pass where the tip
// was: a second memory, filled backwards in time from the next `look_ahead_s` of the recording,
// adds what they saw there where the first holds little or nothing (both everywhere made the
// 16-sensor shaft 10 % worse: sensors' heading errors differ more across time than within it). Each shape is given when its look-ahead has been read (or the
// recording ends), so live use would see it that much later.
#include <deque>
#include <vector>

#include "core/shape/shape_tracker.h"

namespace flexnav {

// What replays use: the distal sensors reach the tip's place within one or two insertion
// pushes (25 mm past the last sensor at 3-30 mm/s).
constexpr double kReplayLookAhead_s = 10.0;

class LookAheadTracker {
 public:
  /// `settings.look_ahead_s` > 0, `smooth` with the path memory; throws std::invalid_argument otherwise.
  LookAheadTracker(const InstrumentConfig& instrument, const ShapePipelineSettings& settings);

  /// As ShapeTracker::push; returns the shapes whose look-ahead is complete now (all at `last`), oldest first.
  std::vector<TimedShape> push(const std::vector<ImuSample>& samples, const Pose& base, double period_s, bool last = false);
  const ChainOrientation& orientation() const { return tracker_.orientation(); }
  void takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups) { tracker_.takeUpsFrom(std::move(ups)); }

 private:
  struct Observation {
    double t_s, depth_mm;
    std::vector<Eigen::Vector3d> tangents;
  };
  struct Waiting {
    ShapeInstant instant;
    std::vector<WeightedTangent> held_before;  // the forward memory at the instant
  };
  void giveReady(double newest_s, bool all, std::vector<TimedShape>& ready);

  std::vector<double> arcs_mm_;
  double length_mm_;
  ShapePipelineSettings settings_;
  ShapeTracker tracker_;
  std::deque<Observation> observations_;  // every kObservationStep_s, newest last
  std::deque<Waiting> waiting_;
};

}  // namespace flexnav
