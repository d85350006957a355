#pragma once
// The instrument's shape kept up to date one instant at a time, for recordings and live streams:
// every sensor's orientation (core/orientation/chain_orientation.h), the cradle reference taken when the still
// start ends (core/shape/cradle_reference.h), the path memory (core/shape/path_memory.h), the sensors'
// slips along the lumen (core/shape/path_slip.h), and one shape every `every_s`
// (core/shape/shape_reconstructor.h).
#include <deque>
#include <optional>
#include <utility>
#include <vector>

#include "core/orientation/chain_orientation.h"
#include "core/shape/cradle_reference.h"
#include "core/shape/cradle_start.h"
#include "core/shape/forming_loop.h"
#include "core/shape/lumen_atlas.h"
#include "core/shape/path_memory.h"
#include "core/shape/path_slip.h"
#include "core/shape/shape_quality.h"
#include "core/shape/shape_reconstructor.h"

namespace flexnav {

struct ShapePipelineSettings {
  ShapeMethod method = ShapeMethod::kSmooth;
  ShapeSettings shape;
  ChainOrientationSettings orientation;
  double every_s = 0.1;  // 0: a shape at every instant (a live view)
  // The instrument rests straight in its cradle (at instrument.base) for this long at the start,
  // or until it is seen to move (core/shape/cradle_start.h), if that is sooner and after 1 s.
  // 0: no cradle reference (orientations are used as the AHRS gives them).
  double cradle_s = 3.0;
  // When the instrument moves within its first second (too soon for a cradle reference): false
  // refuses (the command line, where the user gave the cradle time), true goes on without one
  // (the ParaView readers: a user opening a recording cannot know how it began).
  bool cradle_if_rested = false;
  // Whether a chain calibration that changes the samples was applied to them. Uncalibrated
  // sensors do not read an instrument resting in its cradle as at rest: the refusal then says that
  // the calibration is missing, not that the instrument moved.
  bool samples_calibrated = true;
  // `smooth` only: fill the gaps between sensors from where the shaft has been (core/shape/path_memory.h);
  // the insertion depth is the base's travel along its own axis since the cradle.
  bool path_memory = true;
  PathMemorySettings memory;
  // With the path memory: follow each sensor's slip back along the lumen (core/shape/path_slip.h).
  bool track_slip = true;
  PathSlipSettings slip;
  // `smooth` with the path memory, recordings: also remember where the shaft goes in the next
  // look_ahead_s (core/shape/look_ahead_tracker.h). Each shape then waits that long for its data.
  double look_ahead_s = 0.0;
  // With look_ahead_s, a recording known in full: each sensor's inclination from the replay
  // smoother (core/orientation/orientation_smoother.h), without the accelerometer low-pass's lag.
  bool smooth_inclination = true;
  ChainHealthSettings health;  // how each shape's quality is judged
};

/// Whether the shapes remember the path (the smooth method with the path memory): what the
/// look-ahead and the slips need.
inline bool remembersPath(const ShapePipelineSettings& settings) {
  return settings.path_memory && settings.method == ShapeMethod::kSmooth;
}

struct TimedShape {
  double t_s = 0.0;
  InstrumentShape shape;
  double depth_mm = 0.0;  // insertion depth of the base (insertionDepth_mm; 0 with a fixed base)
  std::vector<double> slips_mm;  // each sensor's slip back along the lumen (empty without the path memory)
  ShapeQuality quality;          // how far it can be trusted (core/shape/shape_quality.h)
};

/// One instant of the chain once the cradle reference is taken: what a shape is made from.
struct ShapeInstant {
  double t_s = 0.0;
  Pose base;
  double depth_mm = 0.0;                          // insertion depth (insertionDepth_mm)
  std::vector<Eigen::Quaterniond> sensor_to_world;  // cradle-corrected, instrument order
  std::vector<Eigen::Vector3d> tangents;            // each sensor's shaft tangent, world
  std::vector<double> slips_mm;                     // each sensor's slip back along the lumen (core/shape/path_slip.h)
  std::vector<double> tangent_sigmas_rad;           // each sensor's tangent error then (core/shape/shape_quality.h)
  unsigned doubts = 0;                              // ShapeDoubt bits then
  // Live, a loop growing or relaxing: how far the lumen beyond `lumen_moved_from_mm` may have
  // moved (the tip's lag behind the handle), added to the sigma of the points there.
  double lumen_moved_mm = 0.0, lumen_moved_from_mm = 0.0;
};

/// Output times every `every_s` from `start`, each taken at the first sample at or after it;
/// every sample when `every_s` is 0.
class OutputSchedule {
 public:
  OutputSchedule(double start_s, double every_s) : next_s_(start_s), every_s_(every_s) {}
  bool due(double t_s);

 private:
  double next_s_, every_s_;
};

/// In the cradle the shaft is straight along the base's x axis: each sensor's true orientation.
Eigen::Quaterniond cradleSensorToWorld(const Pose& base, const SensorMount& sensor);

/// The base's travel along its own axis since `start`: how far the shaft has been pushed in.
double insertionDepth_mm(const Pose& start, const Pose& now);

class ShapeTracker {
 public:
  /// Orientation-based methods (links, arcs, smooth); throws std::invalid_argument otherwise.
  ShapeTracker(const InstrumentConfig& instrument, const ShapePipelineSettings& settings);

  /// One calibrated sample of every sensor (instrument order) taken at the same instant, the
  /// base's pose then, and the time since the previous instant (positive; for the first, the
  /// sampling period). Returns a shape when one is due. `last`: the stream ends here (a cradle still running takes its reference).
  /// `wanted` false: keep the orientations and path memory current but make no shape (a newer
  /// instant follows at once, as in a live stream's burst); a due shape waits for the next call.
  /// Throws std::invalid_argument when the cradle reference is due but the instrument moves.
  std::optional<TimedShape> push(const std::vector<ImuSample>& samples, const Pose& base, double period_s,
                                 bool last = false, bool wanted = true);

  /// push() in parts, for a caller that adds memory of its own (core/shape/look_ahead_tracker.h):
  /// the orientations and path memory advanced by one instant, which is returned once the
  /// cradle reference is taken; due(): a shape is due at t (each due time is answered once);
  /// remembered(): what the path memory holds along the shaft at that instant (empty without
  /// it); shapeAt(): the instant's shape with those tangents.
  std::optional<ShapeInstant> advance(const std::vector<ImuSample>& samples, const Pose& base, double period_s,
                                      bool last = false);
  bool due(double t_s) { return schedule_.due(t_s); }
  std::vector<WeightedTangent> remembered(const ShapeInstant& instant) const;
  TimedShape shapeAt(const ShapeInstant& instant, const std::vector<WeightedTangent>& more) const;

  bool referenced() const { return referenced_; }
  bool remembers() const { return remember_; }
  const ChainOrientation& orientation() const { return orientation_; }
  /// A replay's lag-free inclinations (ChainOrientation::takeUpsFrom), before the first instant.
  void takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups) { orientation_.takeUpsFrom(std::move(ups)); }

 private:
  /// `left_cradle`: the instrument started to move before the cradle time (CradleStart).
  void takeReference(const Pose& base, bool left_cradle);
  void followSlip(ShapeInstant& instant);
  void checkHealth(const std::vector<const ImuSample*>& row, double period_s);
  bool loopMoving(ShapeInstant& instant);

  InstrumentConfig instrument_;
  ShapePipelineSettings settings_;
  std::vector<double> arcs_mm_;
  ShapeReconstructor reconstructor_;
  ChainOrientation orientation_;
  std::vector<OrientationCorrection> corrections_;
  PathMemory memory_;
  LumenAtlas atlas_;
  PathSlip slip_;
  ChainHealth health_;
  FormingLoopDetector loops_;  // live shapes only: a forming loop moves the lumen the memory holds
  double loops_next_s_ = 0.0;
  std::optional<FormingLoop> moving_loop_;  // the loop held while its lag changes
  std::deque<std::pair<double, double>> lags_;  // (t, tip lag) of the loop held, over the last kLagWindow_s
  bool remember_;
  bool started_ = false, referenced_ = false;
  bool cradle_dropped_ = false;  // a cradle time was given, but the instrument moved from the start
  double start_s_ = 0.0;
  OutputSchedule schedule_{0.0, 0.0};
  Pose start_base_;
  CradleStart cradle_start_;
};

}  // namespace flexnav
