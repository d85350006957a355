#include "io/recording/replayed_base.h"

#include "io/recording/recording.h"
#include "io/recording/replay_source.h"

namespace flexnav {

std::optional<ReplayedBase> ReplayedBase::of(const std::string& device_address) {
  const std::string scheme = kReplayScheme;
  if (device_address.compare(0, scheme.size(), scheme) != 0) return std::nullopt;
  RecordingReader reader(parseReplayAddress(device_address.substr(scheme.size())).path);
  if (reader.header().base_source.empty()) return std::nullopt;
  ReplayedBase replayed;
  DecodedFrame frame;
  std::uint64_t received_unix_us = 0;
  while (reader.nextFrame(frame, &received_unix_us) && reader.segment() == 0)  // replays play the first segment
    replayed.recorded_s_.emplace(frame.timestamp_us, received_unix_us * 1e-6);
  replayed.base_ = trackOfStamps(reader.basePoses());
  if (replayed.base_.empty()) return std::nullopt;
  return replayed;
}

std::optional<Pose> ReplayedBase::at(std::uint64_t timestamp_us) const {
  const auto found = recorded_s_.find(timestamp_us);
  if (found == recorded_s_.end()) return std::nullopt;
  return base_.at(found->second);
}

}  // namespace flexnav
