#include "io/live/stream_recorder.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include <iostream>

#include "io/live/base_feed_report.h"
#include "io/live/device_stream.h"
#include "io/live/live_recording.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kReadTimeout_s = 0.05;  // how late a stop may be noticed

class Recorder {
 public:
  Recorder(const StreamRecordingOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), start_(Clock::now()) {}

  StreamRecordingSummary run() {
    const RecordedSession& session = options_.session;
    DeviceStream stream(session.device, options_.reconnect, options_.format, options_.sensors);  // throws before anything is written
    LiveRecording recording(options_.out_path, session);
    std::unique_ptr<BaseFeed> base;
    if (!session.base_source.empty()) base = std::make_unique<BaseFeed>(session.base_source);
    BaseFeedWatch watch(session.base_source);
    StreamRecordingSummary summary;
    const auto seconds_left = [this] { return stop_ ? 0.0 : secondsLeft(); };
    while (seconds_left() > 0.0) {
      const ReceivedFrames got = stream.read(std::min(kReadTimeout_s, secondsLeft()), seconds_left);
      if (got.restarted) recording.restart();
      if (base) {
        recording.storeBase(base->takeNew());
        if (auto line = watch.check(base->counts(), elapsed())) std::cerr << "record: " << *line << std::endl;
      }
      recording.store(got, stream.stats(), stream.format());
      if (summary.format == WireFormat::kAuto) summary.format = stream.format();
      if (got.ended) {
        summary.device_ended = true;
        break;
      }
    }
    if (!recording.created() && stream.stats().wrong_sensors > 0)
      throw std::runtime_error(session.device + ": no frame with the instrument's " + std::to_string(options_.sensors) +
                               " sensors arrived (" + std::to_string(stream.stats().wrong_sensors) +
                               " of another count refused), nothing recorded");
    if (!recording.created()) throw std::runtime_error(session.device + ": no intact frame arrived, nothing recorded");
    if (base) recording.storeBase(base->takeNew());
    recording.finish(stream.stats());
    if (base) summary.base = base->counts();
    summary.stats = stream.stats();
    summary.reconnects = stream.reconnects();
    summary.elapsed_s = elapsed();
    return summary;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double secondsLeft() const { return options_.seconds > 0.0 ? options_.seconds - elapsed() : 1e9; }

  const StreamRecordingOptions& options_;
  const std::atomic<bool>& stop_;
  Clock::time_point start_;
};

}  // namespace

StreamRecordingSummary recordStream(const StreamRecordingOptions& options, const std::atomic<bool>& stop) {
  return Recorder(options, stop).run();
}

}  // namespace flexnav
