#include "io/live/live_recording.h"

#include "io/files/calibration_json.h"
#include "io/files/input_paths.h"

namespace flexnav {

namespace {

constexpr double kStatsEvery_s = 0.1;  // a crash loses at most this much of the error counts
constexpr double kSyncEvery_s = 1.0;   // a power cut loses at most about this much

bool errorCountsDiffer(const DecoderStats& a, const DecoderStats& b) {
  return a.crc_errors != b.crc_errors || a.resyncs != b.resyncs || a.bytes_skipped != b.bytes_skipped ||
         a.unsupported != b.unsupported || a.long_lines != b.long_lines || a.malformed_lines != b.malformed_lines ||
         a.refused() != b.refused() || a.clock_restarts != b.clock_restarts;
}

}  // namespace

LiveRecording::LiveRecording(std::string path, RecordedSession session)
    : path_(std::move(path)), session_(std::move(session)), start_(std::chrono::steady_clock::now()) {
  refuseOutputOverInput(path_);
}

double LiveRecording::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LiveRecording::create(const DecodedFrame& first, WireFormat format) {
  const RecordingHeader header{session_, static_cast<int>(first.sensors.size()), utcNow(), wireFormatName(format)};
  writer_ = std::make_unique<RecordingWriter>(path_, header);
  storeBase(base_waiting_);
  base_waiting_.clear();
}

void LiveRecording::storeBase(const std::vector<TrackedPose>& poses) {
  if (!writer_) {
    constexpr std::size_t kMaxWaiting = 10000;  // the last ones before the first frame are the ones that matter
    base_waiting_.insert(base_waiting_.end(), poses.begin(), poses.end());
    if (base_waiting_.size() > kMaxWaiting)
      base_waiting_.erase(base_waiting_.begin(), base_waiting_.end() - static_cast<std::ptrdiff_t>(kMaxWaiting));
    return;
  }
  for (const TrackedPose& pose : poses) writer_->addBasePose(pose);
}

void LiveRecording::store(const ReceivedFrames& got, const DecoderStats& live, WireFormat format) {
  if (!got.frames.empty() && !writer_) create(got.frames.front(), format);
  if (!writer_) return;
  for (std::size_t k = 0; k < got.frames.size(); ++k) {
    if (got.frames[k].clock_restarted && frames_stored_ > 0) writer_->addRestart();  // a reader's decoder starts afresh there too
    writer_->addFrame(got.frames[k], got.frameUnix_us(k));
    ++frames_stored_;
  }
  const double now = elapsed_s();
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

void LiveRecording::restart() {
  if (writer_) writer_->addRestart();
}

void LiveRecording::finish(const DecoderStats& live) {
  if (!writer_) return;
  writer_->addStats(live);
  writer_->flush();
  writer_->sync();
}

}  // namespace flexnav
