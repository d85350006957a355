#pragma once
// FlexNav recordings (docs/recording.md): append-only and crash-safe. A header (magic, format
// version, JSON with the sensor count, the device and the session's instrument and calibration)
// is followed by length-prefixed records, each with its own CRC-32: the wire frames as received
// (they carry their own CRC too) and, now and then, the live decoder's cumulative statistics.
// A reader skips a damaged record to the next sound one (each record's head and CRC make it
// findable) and reports what it skipped; a cut tail is reported too. Neither is an error.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose_track.h"
#include "core/registration/transform_graph.h"
#include "io/process/stop_request.h"
#include "io/protocol/frame_decoder.h"

namespace flexnav {

// Version 2 adds the tracked base's records; a recording without them is written as version 1,
// which older readers still open.
constexpr std::uint16_t kRecordingFormatVersion = 2;

/// What a session tells of itself in its recording's header, known before the first frame: the
/// recorders and the stream processor are given it and store it as it is.
struct RecordedSession {
  std::string device;            // the address it is recorded from (and the recorder opens)
  std::string instrument_json;   // the session's instrument config; empty: none given
  std::string calibration_json;  // the chain calibration; empty: none given
  // The registration placing the recorded shapes in the model: InstrumentToModel, or
  // TrackerToModel for shapes on a tracked base (the file's "instrument_to_model"); none: none given.
  std::optional<NamedTransform> shapes_to_model;
  std::string base_source;       // where the tracked base comes from (an OpenIGTLink HOST:PORT:NAME); empty: no base records
};

/// What the session's registration is named where its file names none: "InstrumentToModel", or
/// "TrackerToModel" where the base is tracked (its shapes are then in the tracker's frame).
std::string shapesToModelName(const RecordedSession& session);

struct RecordingHeader : RecordedSession {
  int sensors = 0;               // of the first frame
  std::string started_utc;       // ISO 8601
  std::string wire_format = "binary";  // how the device sent its frames (first segment): "binary" or "text"
};

enum class RecordType : std::uint8_t {
  kFrame = 1,    // host receive time u64 (unix us), then one wire frame
  kStats = 2,    // the live decoder's cumulative counts, JSON
  kRestart = 3,  // the device was opened again: a new stream whose sequence and clock start afresh
  kBasePose = 4, // the tracked base: its time stamp and arrival (u64 unix us each), position mm, quaternion w x y z (f64)
};

class RecordingWriter {
 public:
  /// Writes the header beside `path`; the recording replaces `path` at the first flush that holds
  /// a frame (or on closing without an error), never before. Throws std::runtime_error.
  RecordingWriter(const std::string& path, const RecordingHeader& header);
  ~RecordingWriter();  // flushes what is pending, then closes
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Queues one frame record: the frame in its wire form, with the host time it arrived.
  void addFrame(const DecodedFrame& frame, std::uint64_t received_unix_us);
  /// Queues one record of the live decoder's cumulative counts.
  void addStats(const DecoderStats& stats);
  /// Queues a restart marker: the frames after it come from the device opened again.
  void addRestart();
  /// Queues one pose of the tracked base (the header names its source).
  void addBasePose(const TrackedPose& pose);
  /// Hands the queued records to the kernel in one write(): after this a killed process loses
  /// none of them. Throws std::runtime_error on a write error (disk full).
  void flush();
  /// Asks the disk to keep what was flushed (fdatasync), against power loss.
  void sync();

 private:
  void writeAll(const std::vector<std::uint8_t>& bytes);
  void placeFile();
  std::string path_, temp_path_;
  StopCleanup cleanup_;  // the temporary, until it is placed
  int fd_ = -1;
  std::vector<std::uint8_t> pending_;
  bool has_frame_ = false, placed_ = false, failed_ = false;
};

enum class RecordingTail {
  kComplete,   // the file ends after a whole record
  kTruncated,  // the last record was cut short (a crash while writing it)
  kDamaged,    // the bytes after the last sound record are no record at all
};

/// What a reader skipped before its tail: spans of bytes that held no sound record.
struct RecordingDamage {
  int spans = 0;
  std::uint64_t bytes = 0;
  std::uint64_t first_offset = 0;  // where the first span starts
};

class RecordingReader {
 public:
  /// Opens and checks the header; throws std::runtime_error "PATH: what is wrong" (no such
  /// file, not a recording, unsupported format version, truncated or damaged header).
  explicit RecordingReader(const std::string& path);

  const RecordingHeader& header() const { return header_; }
  int formatVersion() const { return format_version_; }
  /// The next stored frame, decoded again; false after the last complete record. `wire_bytes`,
  /// when given, receives the frame's wire bytes exactly as stored.
  bool nextFrame(DecodedFrame& frame, std::uint64_t* received_unix_us = nullptr,
                 std::vector<std::uint8_t>* wire_bytes = nullptr);

  /// The live decoder's counts at the last stats record read so far: CRC errors, resyncs,
  /// skipped bytes (what the stored frames alone cannot tell).
  const DecoderStats& liveStats() const { return live_stats_; }
  /// Counts from decoding the stored frames again: frames, dropped_frames, out_of_order,
  /// sequence_jumps, and the stored frames refused (io/protocol/frame_continuity.h: written by a
  /// recorder before it refused them). Exact even after a crash.
  DecoderStats storedStats() const { return sumOf(earlier_segments_, decoder_.stats()); }
  /// The tracked base's poses read so far, in file order.
  const std::vector<TrackedPose>& basePoses() const { return base_poses_; }
  /// Restart markers read so far: frames of one segment share a sequence and a device clock.
  int segment() const { return segment_; }
  const RecordingDamage& damage() const { return damage_; }
  RecordingTail tail() const { return tail_; }
  std::uint64_t tailOffset() const { return tail_offset_; }  // the end of the last sound record
  std::uint64_t fileBytes() const { return file_bytes_; }

 private:
  enum class ReadResult { kRecord, kEnd, kCut, kBad };
  ReadResult readRecord(RecordType& type, std::vector<std::uint8_t>& payload);
  bool soundRecordAt(std::uint64_t offset);
  bool skipToNextSoundRecord();
  void skipRecord();
  std::string path_;
  std::ifstream in_;
  RecordingHeader header_;
  int format_version_ = 0;
  FrameDecoder decoder_;  // one per segment
  DecoderStats earlier_segments_;
  int segment_ = 0;
  DecoderStats live_stats_;
  std::vector<TrackedPose> base_poses_;
  RecordingDamage damage_;
  RecordingTail tail_ = RecordingTail::kComplete;
  std::uint64_t tail_offset_ = 0;
  std::uint64_t file_bytes_ = 0;
  std::uint64_t record_bytes_ = 0;  // of the record just read
  bool done_ = false;
};

const char* tailName(RecordingTail tail);  // "complete", "truncated", "damaged"

/// "2 damaged spans (1186 bytes from byte 14000) skipped", or "" when there is no damage.
std::string damageSummary(const RecordingDamage& damage);
/// The recording read through once for its damage, before anything is written from it (a stop
/// request is noticed every few thousand frames: throwIfStopRequested).
RecordingDamage scanRecordingDamage(const std::string& path);

/// CRC-32 (ISO-HDLC, as zlib: reflected polynomial 0xEDB88320, init and final XOR 0xFFFFFFFF).
std::uint32_t crc32(const std::uint8_t* data, std::size_t length, std::uint32_t crc = 0);

}  // namespace flexnav
