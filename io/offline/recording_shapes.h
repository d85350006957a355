#pragma once
// A recording's shapes, made the way the live stream makes them (io/live/frame_shape_tracker.h):
// for a replay that scrubs through time; with `settings.look_ahead_s` > 0 with hindsight, as
// `flexnav shape` makes them (core/shape/look_ahead_tracker.h). The instrument and calibration come from the files
// named, else from the recording's header (also for the recording played back as a device).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/registration/transform_graph.h"
#include "core/shape/shape_tracker.h"
#include "io/live/chain_shape_setup.h"
#include "io/recording/recording.h"

namespace flexnav {

struct RecordingShapeOptions {
  std::string instrument_path;   // empty: the recording's instrument
  std::string calibration_path;  // empty: the recording's calibration, if it has one
  ShapePipelineSettings settings;
};

struct RecordingShapes {
  std::vector<TimedShape> shapes;  // in time order; t_s from the first frame
  std::vector<std::uint16_t> sequences;  // of the frame each shape was made at, as the live stream reports it
  std::vector<double> sensor_arcs_mm;  // of the instrument the shapes were made with
  DecoderStats stats;              // of the stored frames (recounted)
  std::uint64_t frames = 0;
  double last_frame_s = 0.0;       // stream time of the last frame read, from the first
  RecordingTail tail = RecordingTail::kComplete;
  RecordingDamage damage;          // bad records passed over
  std::optional<NamedTransform> shapes_to_model;  // the registration stored with it, if any (its header's)
};

/// What a recording's frames become shapes with: the files named (may be empty), else the texts
/// in its header. Throws std::runtime_error "FILE: reason" (no instrument anywhere, a bad file).
ChainShapeSetup recordingShapeSetup(const std::string& path, const RecordingHeader& header,
                                    const std::string& instrument_path, const std::string& calibration_path);

/// What a device's frames become shapes with: the files named, and for a recording played back
/// (replay:FILE[?speed=S]) its header's instrument and calibration where no file is named, so
/// that a replay brings its own. Throws std::runtime_error or std::invalid_argument "reason".
ChainShapeSetup deviceShapeSetup(const std::string& device, const std::string& instrument_path,
                                 const std::string& calibration_path);

/// Throws std::runtime_error with one clear line: not a recording, no instrument anywhere,
/// frames that do not fit the instrument, an instrument that moved in its cradle.
RecordingShapes shapesOfRecording(const std::string& path, const RecordingShapeOptions& options);

}  // namespace flexnav
