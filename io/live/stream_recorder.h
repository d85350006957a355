#pragma once
// Records a device's frame stream to a recording (io/recording/recording.h): reads with a short timeout so
// it stops on time, decodes, and hands every decoded frame to the kernel as soon as it arrives,
// so a killed recorder loses no frame it had decoded. Optionally reopens a device that went
// away, with back-off, as a USB serial port does when its cable is pulled.
#include <atomic>
#include <cstdint>
#include <string>

#include "io/live/base_feed.h"
#include "io/protocol/wire_decoder.h"
#include "io/recording/recording.h"

namespace flexnav {

struct StreamRecordingOptions {
  // Stored in the header; its device is the address opened (streamDevices(), io/live/device_stream.h),
  // its base_source the tracked base's OpenIGTLink HOST:PORT:NAME (empty: none).
  RecordedSession session;
  WireFormat format = WireFormat::kAuto;  // of the device's stream; kAuto: found out per opening
  std::string out_path;
  double seconds = 0.0;          // 0: until the device ends (or `stop`)
  bool reconnect = false;        // reopen the device when it ends or fails, until `seconds`
  std::size_t sensors = 0;       // the instrument's, which every frame must have; 0: the first frame's
};

struct StreamRecordingSummary {
  DecoderStats stats;       // the live decoder's
  WireFormat format = WireFormat::kAuto;  // as the first frame settled it; kAuto: no frame
  int reconnects = 0;       // times the device was opened again
  double elapsed_s = 0.0;
  bool device_ended = false;  // stopped because the device ended, not on time or `stop`
  BaseFeedCounts base;      // of the tracked base; zero without one
};

/// Opens the device first (a bad address throws std::runtime_error and writes nothing), then
/// creates the recording at the first frame. Throws when no frame arrived at all.
StreamRecordingSummary recordStream(const StreamRecordingOptions& options, const std::atomic<bool>& stop);

}  // namespace flexnav
