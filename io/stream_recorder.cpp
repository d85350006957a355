#include "io/stream_recorder.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "io/byte_source.h"
#include "io/calibration_json.h"

namespace flexnav {

namespace {

using Clock = std::chrono::steady_clock;

constexpr double kReadTimeout_s = 0.05;   // how late a stop may be noticed
constexpr double kStatsEvery_s = 0.1;     // a crash loses at most this much of the error counts
constexpr double kSyncEvery_s = 1.0;      // a power cut loses at most about this much
constexpr double kFirstBackoff_s = 0.1;
constexpr double kMaxBackoff_s = 2.0;

std::uint64_t unixMicroseconds() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::system_clock::now().time_since_epoch()).count());
}

bool errorCountsDiffer(const DecoderStats& a, const DecoderStats& b) {
  return a.crc_errors != b.crc_errors || a.resyncs != b.resyncs || a.bytes_skipped != b.bytes_skipped ||
         a.unsupported != b.unsupported || a.long_lines != b.long_lines || a.malformed_lines != b.malformed_lines;
}

class Recorder {
 public:
  Recorder(const StreamRecordingOptions& options, const std::atomic<bool>& stop)
      : options_(options), stop_(stop), start_(Clock::now()), decoder_(options.format) {}

  StreamRecordingSummary run() {
    source_ = ByteSource::open(options_.device);  // throws before anything is written
    StreamRecordingSummary summary;
    while (!timeUp() && !stop_) {
      if (!source_ && !reopen(summary)) break;
      std::uint8_t chunk[1 << 16];
      const ByteRead got = source_->read(chunk, sizeof chunk, std::min(kReadTimeout_s, secondsLeft()));
      store(decoder_.push(chunk, got.bytes));
      if (got.ended) {
        source_.reset();
        if (!options_.reconnect) {
          summary.device_ended = true;
          break;
        }
      }
    }
    if (!writer_) throw std::runtime_error(options_.device + ": no intact frame arrived, nothing recorded");
    writer_->addStats(liveStats());
    writer_->flush();
    writer_->sync();
    summary.stats = liveStats();
    summary.format = format_;
    summary.elapsed_s = elapsed();
    return summary;
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double secondsLeft() const { return options_.seconds > 0.0 ? options_.seconds - elapsed() : 1e9; }
  bool timeUp() const { return options_.seconds > 0.0 && secondsLeft() <= 0.0; }

  // Back-off doubling from 0.1 s to 2 s between tries; false when time is up or stopped.
  bool reopen(StreamRecordingSummary& summary) {
    double backoff = kFirstBackoff_s;
    while (!timeUp() && !stop_) {
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(backoff, secondsLeft())));
      try {
        source_ = ByteSource::open(options_.device);
        ++summary.reconnects;
        startNewStream();
        return true;
      } catch (const std::runtime_error&) {
        backoff = std::min(2.0 * backoff, kMaxBackoff_s);
      }
    }
    return false;
  }

  // The device may have restarted: its sequence and clock need not continue the last ones.
  void startNewStream() {
    earlier_streams_ = liveStats();
    decoder_ = WireDecoder(options_.format);
    if (writer_) writer_->addRestart();
  }

  DecoderStats liveStats() const { return sumOf(earlier_streams_, decoder_.stats()); }

  void store(const std::vector<DecodedFrame>& frames) {
    if (!frames.empty() && !writer_) {
      format_ = decoder_.format();
      createRecording(frames.front());
    }
    if (!writer_) return;
    const std::uint64_t now_us = unixMicroseconds();
    for (const auto& frame : frames) writer_->addFrame(frame, now_us);
    const double now = elapsed();
    const DecoderStats live = liveStats();
    if (errorCountsDiffer(live, stats_written_) && now - last_stats_s_ >= kStatsEvery_s) {
      writer_->addStats(live);
      stats_written_ = live;
      last_stats_s_ = now;
    }
    writer_->flush();
    if (now - last_sync_s_ >= kSyncEvery_s) {
      writer_->sync();
      last_sync_s_ = now;
    }
  }

  void createRecording(const DecodedFrame& first) {
    RecordingHeader header;
    header.sensors = static_cast<int>(first.sensors.size());
    header.device = options_.device;
    header.started_utc = utcNow();
    header.wire_format = wireFormatName(format_);
    header.instrument_json = options_.instrument_json;
    header.calibration_json = options_.calibration_json;
    writer_ = std::make_unique<RecordingWriter>(options_.out_path, header);
  }

  const StreamRecordingOptions& options_;
  const std::atomic<bool>& stop_;
  Clock::time_point start_;
  std::unique_ptr<ByteSource> source_;
  WireDecoder decoder_;           // of the device as opened last
  WireFormat format_ = WireFormat::kAuto;  // of the first frame
  DecoderStats earlier_streams_;  // of the openings before
  std::unique_ptr<RecordingWriter> writer_;
  DecoderStats stats_written_;
  double last_stats_s_ = -1e9;
  double last_sync_s_ = 0.0;
};

}  // namespace

StreamRecordingSummary recordStream(const StreamRecordingOptions& options, const std::atomic<bool>& stop) {
  return Recorder(options, stop).run();
}

}  // namespace flexnav
