#include "io/recording/recording_samples.h"

#include <filesystem>
#include <stdexcept>

#include "core/common/raw_counts.h"
#include "io/files/raw_scale_json.h"
#include "io/recording/recording.h"
#include "io/recording/timed_frames.h"

namespace flexnav {

bool isRecordingPath(const std::string& path) { return std::filesystem::path(path).extension() == ".fnrec"; }

std::map<int, std::vector<ImuSample>> samplesOfRecording(const std::string& path) {
  RecordingReader reader(path);
  if (reader.header().instrument_json.empty())
    throw std::runtime_error(path + ": the recording has no instrument (record --instrument), so its counts have no units");
  const RawScale scale = rawScaleOfInstrument(reader.header().instrument_json, path).scale;
  std::map<int, std::vector<ImuSample>> samples;
  DecodedFrame frame;
  double t_s = 0.0;
  TimedFrames frames(reader);
  while (frames.next(frame, t_s)) {
    for (std::size_t i = 0; i < frame.sensors.size(); ++i)
      samples[static_cast<int>(i)].push_back(physicalSample(frame.sensors[i], scale, t_s, static_cast<int>(i)));
  }
  if (reader.damage().spans) throw std::runtime_error(path + ": " + damageSummary(reader.damage()));
  if (samples.empty()) throw std::runtime_error(path + ": no frames");
  return samples;
}

}  // namespace flexnav
