#pragma once
// The live half of the device stream, on its own thread outside any VTK pipeline: reads the
// device (io/live/device_stream.h, reconnecting with back-off), optionally records what it receives
// (io/live/live_recording.h), turns each frame into the instrument's shape (io/live/frame_shape_tracker.h)
// and hands the newest state to consumers through a small bounded queue that drops the oldest
// (io/live/bounded_queue.h): a view wants the latest shape, never a backlog. A consumer that
// sends each state on at once takes it on this thread instead (StreamProcessorSettings::on_state).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/registration/transform_graph.h"
#include "core/shape/shape_quality.h"
#include "core/shape/shape_reconstructor.h"
#include "io/live/base_feed.h"
#include "io/live/bounded_queue.h"
#include "io/live/chain_shape_setup.h"
#include "io/live/device_stream.h"
#include "io/recording/replayed_base.h"
#include "io/protocol/frame_decoder.h"

namespace flexnav {

struct LiveState;

struct StreamProcessorSettings {
  std::string device;        // address for streamDevices() (io/live/device_stream.h)
  ChainShapeSetup setup;     // instrument, raw scale, calibration, shape settings (every_s 0: every frame)
  bool reconnect = true;     // reopen a device that went away, with back-off
  std::size_t queue_capacity = 4;
  std::string record_path;   // also record what arrives here; empty: no recording
  // Stored in the recording's header: the registration placing its shapes in the model
  // (InstrumentToModel, or TrackerToModel on a tracked base); the header's device, base and
  // texts are `device`, `base_address` and the setup's.
  std::optional<NamedTransform> record_shapes_to_model;
  // The tracked base over OpenIGTLink, HOST:PORT:NAME (io/live/base_feed.h); empty: a replay:FILE
  // device's recorded base (io/recording/replayed_base.h), else fixed at the instrument's base pose.
  std::string base_address;
  // When set, each new state goes to it on the processor's thread instead of to the queue
  // (takeNewest then gets none): a consumer that only sends it on (the OpenIGTLink broadcast)
  // saves the hand-over to a thread of its own, a wake-up a busy CPU may delay by milliseconds.
  // The next read waits for it: it must be quick. What it throws stops the thread (counts().error).
  std::function<void(LiveState&&)> on_state;
};

/// One shape and what it came from.
struct LiveState {
  std::uint16_t sequence = 0;         // of the frame the shape belongs to
  std::uint64_t timestamp_us = 0;     // the device clock (unwrapped) at that frame
  double t_s = 0.0;                   // stream time from the first frame (io/protocol/stream_clock.h)
  std::uint64_t received_unix_us = 0; // host time of the frame (ReceivedFrames::frameUnix_us)
  std::chrono::steady_clock::time_point received;  // when the read that brought it arrived, for latencies
  InstrumentShape shape;              // centreline (arc, position) and sensor positions, mm
  double depth_mm = 0.0;              // insertion depth of the tracked base (0 with a fixed base)
  ShapeQuality quality;               // how far the shape can be trusted (core/shape/shape_quality.h)
  DecoderStats stats;                 // the decoder's counts after the read that brought the frame, every opening summed
  int reconnects = 0;
  std::uint64_t states_dropped = 0;   // states no consumer took before this one
};

/// The processor's totals, for a consumer that wants them between states.
struct StreamProcessorCounts {
  DecoderStats stats;
  int reconnects = 0;
  std::uint64_t shapes = 0;
  std::uint64_t frames_superseded = 0;  // arrived with a newer frame in the same read: no shape made
  std::uint64_t states_dropped = 0;     // shapes no consumer took before a newer one
  BaseFeedCounts base;                  // of the tracked base (--base-igtl); zero without one
  bool device_open = false;             // false between a hang-up and the device's reopening
  std::optional<std::chrono::steady_clock::time_point> last_frame;  // when the newest intact frame arrived
  std::optional<ShapeQuality> newest_quality;  // of the newest shape made; none before the first
  bool running = false;
  std::string error;  // why the thread stopped early; empty otherwise
};

class StreamProcessor {
 public:
  /// Opens the device and starts the thread; a bad address throws std::runtime_error before any
  /// thread starts. Later failures (a recording that cannot be written, frames that do not fit
  /// the instrument) stop the thread and are told by counts().error.
  explicit StreamProcessor(StreamProcessorSettings settings);
  ~StreamProcessor();  // stops and joins
  StreamProcessor(const StreamProcessor&) = delete;
  StreamProcessor& operator=(const StreamProcessor&) = delete;

  /// The newest state, waiting at most `timeout_s` for one; older states are dropped.
  std::optional<LiveState> takeNewest(double timeout_s) { return queue_.takeNewest(timeout_s); }
  bool hasNewState() const { return !queue_.empty(); }
  StreamProcessorCounts counts() const;

  /// Stops the thread (at most one read timeout late) and finishes the recording.
  void stop();

 private:
  void run();
  void process();
  void publish(TimedShape shape, const DecodedFrame& frame, std::uint64_t frame_unix_us,
               std::chrono::steady_clock::time_point received);
  std::optional<Pose> baseOf(const DecodedFrame& frame, std::uint64_t frame_unix_us) const;

  StreamProcessorSettings settings_;
  std::unique_ptr<DeviceStream> stream_;
  std::unique_ptr<BaseFeed> base_;
  std::optional<ReplayedBase> replayed_base_;  // a recording played back as the device, with its tracked base
  BoundedQueue<LiveState> queue_;
  std::atomic<bool> stop_{false};
  mutable std::mutex counts_mutex_;
  StreamProcessorCounts counts_;
  std::thread thread_;
};

}  // namespace flexnav
