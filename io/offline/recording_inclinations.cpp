#include "io/offline/recording_inclinations.h"

#include "core/common/memory_bound.h"
#include "core/orientation/orientation_smoother.h"
#include "io/live/frame_shape_tracker.h"
#include "io/process/stop_request.h"
#include "io/recording/recording.h"

namespace flexnav {

namespace {

constexpr std::size_t kBoundCheckFrames = 65536;  // about 11 min at 100 Hz between memory checks

// The series held for the smoother, and the ups made from them, up to `frames`.
bool withinMemoryBound(std::size_t frames, std::size_t sensors) {
  return static_cast<double>(frames) * sensors * (sizeof(ImuSample) + sizeof(Eigen::Vector3d)) <= kMemoryLimit_bytes;
}

}  // namespace

std::optional<std::vector<std::vector<Eigen::Vector3d>>> recordingUps(const std::string& path, const ChainShapeSetup& setup) {
  RecordingReader reader(path);
  FrameShapeTracker rows(setup);
  const std::size_t sensors = setup.instrument.sensors.size();
  std::vector<std::vector<ImuSample>> series(sensors);
  DecodedFrame frame;
  std::uint64_t received_unix_us = 0;
  std::size_t frames = 0;
  std::optional<int> segment;
  while (reader.nextFrame(frame, &received_unix_us)) {
    if (segment && reader.segment() != *segment) return std::nullopt;
    segment = reader.segment();
    if (++frames % kBoundCheckFrames == 0 && !withinMemoryBound(frames + kBoundCheckFrames, sensors)) return std::nullopt;
    if (frames % 1024 == 0) throwIfStopRequested();
    const std::optional<std::vector<ImuSample>> row = rows.takeRow(frame, received_unix_us, false);
    if (!row) continue;
    for (std::size_t i = 0; i < sensors; ++i) series[i].push_back((*row)[i]);
  }
  if (series.front().size() < 2) return std::nullopt;
  std::vector<std::vector<Eigen::Vector3d>> ups(sensors);
  for (std::size_t i = 0; i < sensors; ++i) {
    ups[i] = smoothedUps(series[i], setup.settings.orientation.ahrs);
    std::vector<ImuSample>().swap(series[i]);  // one sensor's series at a time beside the ups
  }
  return ups;
}

}  // namespace flexnav
