#pragma once
// One tool's track out of a PLUS sequence (io/files/plus_sequence.h), as `import-mha` turns it
// into FlexNav's pose CSV: its frames with status OK, each a rigid pose (core/common/pose_check.h).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "core/common/samples.h"
#include "io/files/plus_sequence.h"

namespace flexnav {

/// The transform's name without the field's "Transform" suffix (BaseToTrackerTransform is BaseToTracker).
std::string plusTransformName(const std::string& given);

/// How many of the transform's frames have status OK; 0 for a name the sequence lacks.
std::size_t plusFramesOk(const PlusSequence& sequence, const std::string& name);

struct PlusTrackPoses {
  std::vector<std::pair<double, Pose>> poses;  // (timestamp s, pose mm) of the frames with status OK
  std::size_t frames_left_out = 0;             // the others
};

/// Throws std::invalid_argument "NAMETransform, frame N: why" for an OK frame that is no rigid
/// pose, std::out_of_range for a name the sequence lacks.
PlusTrackPoses plusTrackPoses(const PlusSequence& sequence, const std::string& name);

}  // namespace flexnav
