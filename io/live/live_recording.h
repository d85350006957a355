#pragma once
// A recording written while a device streams (docs/recording.md): created at the first intact
// frame (its sensor count goes in the header), every batch of frames handed to the kernel at
// once so a killed process loses none it had decoded, the live decoder's error counts every
// 0.1 s when they changed, fdatasync every second, a restart marker when the device was opened
// again or its stream started afresh (io/protocol/frame_continuity.h).
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/protocol/received_frames.h"
#include "io/protocol/frame_decoder.h"
#include "io/protocol/wire_decoder.h"
#include "io/recording/recording.h"

namespace flexnav {

class LiveRecording {
 public:
  /// Writes to `path` with `session` in the header (and the first frame's sensor count, format and time).
  LiveRecording(std::string path, RecordedSession session);

  /// The frames of one read (io/protocol/received_frames.h), each stored with its host time; `live` the decoder's counts after them.
  /// Throws std::runtime_error when the file cannot be created or written.
  /// `format`: the stream's, written into the header with the first frame.
  void store(const ReceivedFrames& got, const DecoderStats& live, WireFormat format = WireFormat::kBinary);
  /// Poses of the tracked base; those before the first frame wait for the file to be created.
  void storeBase(const std::vector<TrackedPose>& poses);
  /// The device was opened again: the frames after this begin a new segment.
  void restart();
  /// The last counts, flushed and synced. Nothing happens when no frame ever came.
  void finish(const DecoderStats& live);

  bool created() const { return writer_ != nullptr; }

 private:
  void create(const DecodedFrame& first, WireFormat format);
  double elapsed_s() const;

  std::string path_;
  RecordedSession session_;
  std::chrono::steady_clock::time_point start_;
  std::unique_ptr<RecordingWriter> writer_;
  std::vector<TrackedPose> base_waiting_;
  std::uint64_t frames_stored_ = 0;
  DecoderStats stats_written_;
  double last_stats_s_ = -1e9;
  double last_sync_s_ = 0.0;
};

}  // namespace flexnav
