#include "io/files/plus_track.h"

#include <stdexcept>

#include "core/common/pose_check.h"

namespace flexnav {

namespace {
constexpr const char* kSuffix = "Transform";
constexpr std::size_t kSuffixLength = 9;
}  // namespace

std::string plusTransformName(const std::string& given) {
  const bool suffixed = given.size() > kSuffixLength && given.compare(given.size() - kSuffixLength, kSuffixLength, kSuffix) == 0;
  return suffixed ? given.substr(0, given.size() - kSuffixLength) : given;
}

std::size_t plusFramesOk(const PlusSequence& sequence, const std::string& name) {
  const auto found = sequence.transforms.find(name);
  if (found == sequence.transforms.end()) return 0;
  std::size_t ok = 0;
  for (const auto& m : found->second) ok += m.has_value();
  return ok;
}

PlusTrackPoses plusTrackPoses(const PlusSequence& sequence, const std::string& name) {
  PlusTrackPoses track;
  const auto& frames = sequence.transforms.at(name);
  for (std::size_t n = 0; n < frames.size(); ++n) {
    if (!frames[n]) continue;
    const PoseFault fault = transformFault(*frames[n]);
    if (fault != PoseFault::kNone)
      throw std::invalid_argument(name + "Transform, frame " + std::to_string(n) + ": " + poseFaultText(fault));
    track.poses.emplace_back(sequence.timestamps_s[n], poseOfTransform(*frames[n]));
  }
  track.frames_left_out = sequence.timestamps_s.size() - track.poses.size();
  return track;
}

}  // namespace flexnav
