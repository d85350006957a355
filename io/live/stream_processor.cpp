#include "io/live/stream_processor.h"

#include <stdexcept>

#include "io/live/frame_shape_tracker.h"
#include "io/live/live_recording.h"

namespace flexnav {

namespace {

constexpr double kReadTimeout_s = 0.05;  // how late a stop may be noticed
constexpr double kForever_s = 1e9;
constexpr std::uint64_t kWrongDevice = 100;  // frames in a row of another sensor count: not this instrument

// Throws once `kWrongDevice` frames in a row were refused for their sensor count: a device that
// is another chain, not a frame that lied.
class WrongDeviceCheck {
 public:
  void check(const DecoderStats& before, const DecoderStats& after, const ChainShapeSetup& setup) {
    if (after.frames != before.frames) in_a_row_ = 0;
    in_a_row_ += after.wrong_sensors - before.wrong_sensors;
    if (in_a_row_ >= kWrongDevice)
      throw std::runtime_error("the device's frames do not have the instrument's " +
                               std::to_string(setup.instrument.sensors.size()) + " sensors (" + std::to_string(in_a_row_) +
                               " in a row refused; instrument: " + setup.instrument.name + ")");
  }

 private:
  std::uint64_t in_a_row_ = 0;
};

}  // namespace

StreamProcessor::StreamProcessor(StreamProcessorSettings settings)
    : settings_(std::move(settings)),
      stream_(std::make_unique<DeviceStream>(settings_.device, settings_.reconnect, WireFormat::kAuto,
                                             settings_.setup.instrument.sensors.size())),
      queue_(settings_.queue_capacity) {
  FrameShapeTracker check(settings_.setup);  // bad shape settings fail here, not in the thread
  if (!settings_.base_address.empty()) base_ = std::make_unique<BaseFeed>(settings_.base_address);
  else replayed_base_ = ReplayedBase::of(settings_.device);
  counts_.running = true;
  counts_.device_open = true;  // opened above
  thread_ = std::thread([this] { run(); });
}

StreamProcessor::~StreamProcessor() { stop(); }

void StreamProcessor::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

StreamProcessorCounts StreamProcessor::counts() const {
  std::lock_guard<std::mutex> lock(counts_mutex_);
  StreamProcessorCounts counts = counts_;
  counts.states_dropped = queue_.dropped();
  if (base_) counts.base = base_->counts();
  return counts;
}

void StreamProcessor::run() {
  std::string error;
  try {
    process();
  } catch (const std::exception& e) {
    error = e.what();
  }
  std::lock_guard<std::mutex> lock(counts_mutex_);
  counts_.running = false;
  counts_.error = error;
}

void StreamProcessor::process() {
  FrameShapeTracker tracker(settings_.setup);
  std::unique_ptr<LiveRecording> recording;
  if (!settings_.record_path.empty())
    recording = std::make_unique<LiveRecording>(
        settings_.record_path, RecordedSession{settings_.device, settings_.setup.instrument_json, settings_.setup.calibration_json,
                                               settings_.record_shapes_to_model, settings_.base_address});
  const auto seconds_left = [this] { return stop_ ? 0.0 : kForever_s; };
  bool ended = false;
  WrongDeviceCheck wrong_device;
  while (!stop_ && !ended) {
    const DecoderStats before = stream_->stats();
    const ReceivedFrames got = stream_->read(kReadTimeout_s, seconds_left);
    wrong_device.check(before, stream_->stats(), settings_.setup);
    ended = got.ended;
    if (recording) {
      if (got.restarted) recording->restart();
      if (base_) recording->storeBase(base_->takeNew());
      recording->store(got, stream_->stats());
    }
    // Frames that arrived together: only the newest gets a shape, the others would be dropped
    // from the queue at once anyway (and building them would delay the newest).
    bool new_segment = got.restarted;
    for (std::size_t k = 0; k < got.frames.size(); ++k) {
      const DecodedFrame& frame = got.frames[k];
      const std::uint64_t frame_unix_us = got.frameUnix_us(k);
      const bool newest = k + 1 == got.frames.size();
      new_segment = new_segment || frame.clock_restarted;
      if (auto shape = tracker.push(frame, frame_unix_us, new_segment, false, newest, baseOf(frame, frame_unix_us)))
        publish(std::move(*shape), frame, frame_unix_us, got.received);
      new_segment = false;
    }
    std::lock_guard<std::mutex> lock(counts_mutex_);
    if (!got.frames.empty()) {
      counts_.frames_superseded += got.frames.size() - 1;
      counts_.last_frame = got.received;
    }
    counts_.device_open = stream_->open();
    counts_.stats = stream_->stats();
    counts_.reconnects = stream_->reconnects();
  }
  if (recording) recording->finish(stream_->stats());
}

std::optional<Pose> StreamProcessor::baseOf(const DecodedFrame& frame, std::uint64_t frame_unix_us) const {
  if (base_) return base_->at(frame_unix_us);
  if (replayed_base_) return replayed_base_->at(frame.timestamp_us);
  return std::nullopt;
}

void StreamProcessor::publish(TimedShape shape, const DecodedFrame& frame, std::uint64_t frame_unix_us,
                              std::chrono::steady_clock::time_point received) {
  LiveState state;
  state.sequence = frame.sequence;
  state.timestamp_us = frame.timestamp_us;
  state.t_s = shape.t_s;
  state.received_unix_us = frame_unix_us;
  state.received = received;
  state.shape = std::move(shape.shape);
  state.depth_mm = shape.depth_mm;
  state.quality = shape.quality;
  state.stats = stream_->stats();
  state.reconnects = stream_->reconnects();
  state.states_dropped = queue_.dropped();
  if (settings_.on_state) settings_.on_state(std::move(state));
  else queue_.push(std::move(state));
  std::lock_guard<std::mutex> lock(counts_mutex_);
  ++counts_.shapes;
  counts_.newest_quality = shape.quality;
}

}  // namespace flexnav
