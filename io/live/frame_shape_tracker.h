#pragma once
// Decoded frames into shapes, the same way live and in replay: raw counts to physical units
// (the instrument's raw scale), the chain calibration, the stream's time (io/protocol/stream_clock.h),
// then the shape tracker (core/shape/shape_tracker.h) with the base tracked or fixed at the instrument's base pose.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/shape/look_ahead_tracker.h"
#include "core/shape/shape_tracker.h"
#include "io/live/chain_shape_setup.h"
#include "io/protocol/frame_decoder.h"
#include "io/protocol/stream_clock.h"

namespace flexnav {

class FrameShapeTracker {
 public:
  explicit FrameShapeTracker(const ChainShapeSetup& setup);

  /// One frame, received at `received_unix_us`. `new_segment`: the first frame after the device
  /// was opened again (no integration across the gap). `last`: the stream ends here. `wanted`
  /// false: a newer frame follows at once, so no shape for this one (core/shape/shape_tracker.h).
  /// `base`: the base's pose then (a tracked base); none: fixed at the instrument's base pose.
  /// Returns a shape when one is due; late frames are passed over. Throws std::runtime_error for
  /// a frame whose sensor count is not the instrument's, or an instrument that moved in its cradle.
  std::optional<TimedShape> push(const DecodedFrame& frame, std::uint64_t received_unix_us, bool new_segment,
                                 bool last = false, bool wanted = true, const std::optional<Pose>& base = std::nullopt);

  /// push() for a recording read whole: with `settings.look_ahead_s` > 0 each shape comes once
  /// its look-ahead has been read (core/shape/look_ahead_tracker.h), all of them at `last`;
  /// without, as push().
  std::vector<TimedShape> pushRecorded(const DecodedFrame& frame, std::uint64_t received_unix_us, bool new_segment,
                                       bool last, const std::optional<Pose>& base);

  /// The calibrated row pushRecorded() would take from this frame, the clock advanced as it would
  /// be; none for a late frame. For a pass over a recording ahead of its shapes, on a tracker of
  /// its own (io/offline/recording_inclinations.h).
  std::optional<std::vector<ImuSample>> takeRow(const DecodedFrame& frame, std::uint64_t received_unix_us, bool new_segment);
  /// Each sensor's lag-free inclination at every frame pushRecorded() will take (ChainOrientation::takeUpsFrom);
  /// used with a look-ahead only. Before the first frame.
  void takeUpsFrom(std::vector<std::vector<Eigen::Vector3d>> ups);

  /// The frame's stream time of the last frame pushed, in s.
  double lastTime_s() const { return last_t_s_; }

 private:
  const std::vector<ImuSample>& calibratedRow(const DecodedFrame& frame, double t_s);
  /// The frame's stream time, the period since the last one kept; none for a late frame.
  std::optional<double> advanceClock(const DecodedFrame& frame, std::uint64_t received_unix_us, bool new_segment);

  ChainShapeSetup setup_;
  ShapeTracker tracker_;
  std::optional<LookAheadTracker> ahead_;  // recordings with a look-ahead
  StreamClock clock_;
  std::vector<ImuSample> row_;
  bool started_ = false;
  double last_t_s_ = 0.0;
  double last_period_s_ = 0.005;
};

}  // namespace flexnav
