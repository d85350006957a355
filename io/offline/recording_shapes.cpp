#include "io/offline/recording_shapes.h"

#include <iterator>
#include <map>
#include <optional>
#include <stdexcept>

#include "io/files/input_paths.h"
#include "io/live/frame_shape_tracker.h"
#include "io/offline/recording_inclinations.h"
#include "io/process/stop_request.h"
#include "io/recording/replay_source.h"

namespace flexnav {

namespace {

struct StoredFrame {
  DecodedFrame frame;
  std::uint64_t received_unix_us = 0;
  int segment = 0;
};

std::optional<StoredFrame> nextStored(RecordingReader& reader) {
  StoredFrame stored;
  if (!reader.nextFrame(stored.frame, &stored.received_unix_us)) return std::nullopt;
  stored.segment = reader.segment();
  return stored;
}

// The tracked base as recorded, on the frames' clock (Unix s); empty without base records.
PoseTrack recordedBase(const std::string& path) {
  RecordingReader reader(path);
  DecodedFrame frame;
  while (reader.nextFrame(frame)) {
  }
  return trackOfStamps(reader.basePoses());
}

}  // namespace

ChainShapeSetup recordingShapeSetup(const std::string& path, const RecordingHeader& header,
                                    const std::string& instrument_path, const std::string& calibration_path) {
  std::string instrument = header.instrument_json, instrument_source = path + " (its instrument)";
  if (!instrument_path.empty()) {
    instrument = fileText(instrument_path, "instrument config");
    instrument_source = instrument_path;
  }
  if (instrument.empty()) throw std::runtime_error(path + ": the recording has no instrument config; name one");
  std::string calibration = header.calibration_json, calibration_source = path + " (its calibration)";
  if (!calibration_path.empty()) {
    calibration = calibrationFileText(calibration_path);
    calibration_source = calibration_path;
  }
  return chainShapeSetupOf(instrument, instrument_source, calibration, calibration_source);
}

ChainShapeSetup deviceShapeSetup(const std::string& device, const std::string& instrument_path,
                                 const std::string& calibration_path) {
  const std::string scheme = kReplayScheme;
  if (device.rfind(scheme, 0) != 0) return readChainShapeSetup(instrument_path, calibration_path);
  const std::string path = parseReplayAddress(device.substr(scheme.size())).path;
  return recordingShapeSetup(path, RecordingReader(path).header(), instrument_path, calibration_path);
}

RecordingShapes shapesOfRecording(const std::string& path, const RecordingShapeOptions& options) {
  RecordingReader reader(path);
  ChainShapeSetup setup = recordingShapeSetup(path, reader.header(), options.instrument_path, options.calibration_path);
  setup.settings = options.settings;
  FrameShapeTracker tracker(setup);
  if (setup.settings.look_ahead_s > 0.0 && setup.settings.smooth_inclination)
    if (auto ups = recordingUps(path, setup)) tracker.takeUpsFrom(std::move(*ups));
  const PoseTrack base = reader.header().base_source.empty() ? PoseTrack() : recordedBase(path);
  RecordingShapes result;
  result.sensor_arcs_mm = setup.instrument.sensorArcs_mm();
  // One frame ahead, so that the tracker knows the last one (a cradle still running ends there).
  std::optional<StoredFrame> current = nextStored(reader);
  int segment = current ? current->segment : 0;
  std::map<double, std::uint16_t> sequences;  // of the frames whose shapes are yet to come
  while (current) {
    std::optional<StoredFrame> next = nextStored(reader);
    const bool new_segment = current->segment != segment;
    segment = current->segment;
    const std::optional<Pose> base_then =
        base.empty() ? std::nullopt : std::optional<Pose>(base.at(current->received_unix_us * 1e-6));
    const double before_s = tracker.lastTime_s();
    std::vector<TimedShape> shapes = tracker.pushRecorded(current->frame, current->received_unix_us, new_segment, !next, base_then);
    // A frame taken moves the tracker's time on; the first one taken may be at 0 s, as it starts.
    if (result.frames == 0 || tracker.lastTime_s() != before_s) sequences.emplace(tracker.lastTime_s(), current->frame.sequence);
    for (TimedShape& shape : shapes) {
      // A shape with a look-ahead comes later than its frame: the sequence of the frame at its time.
      const auto at = sequences.find(shape.t_s);
      result.sequences.push_back(at == sequences.end() ? current->frame.sequence : at->second);
      sequences.erase(sequences.begin(), at == sequences.end() ? at : std::next(at));
      result.shapes.push_back(std::move(shape));
    }
    if (++result.frames % 1024 == 0) throwIfStopRequested();  // a few ms of shapes
    current = std::move(next);
  }
  if (result.frames == 0) throw std::runtime_error(path + ": the recording holds no frame");
  result.last_frame_s = tracker.lastTime_s();
  result.stats = reader.storedStats();
  result.tail = reader.tail();
  result.damage = reader.damage();
  result.shapes_to_model = reader.header().shapes_to_model;
  return result;
}

}  // namespace flexnav
