// libFuzzer target: any bytes from a tracker's server, fed in arbitrary pieces, must never crash
// the pose receiver's reader (io/igtl/igtl_message_reader.h with poseReadRules) nor make it hold
// more than one header and one TRANSFORM body; what it hands out is a 48-byte TRANSFORM of the
// tool's name, and its pose, when there is one, is finite with a unit quaternion.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "io/igtl/igtl_pose_receiver.h"
#include "io/live/tracker_pose_gate.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  flexnav::IgtlMessageReader reader(flexnav::poseReadRules("BaseToTracker"));
  std::vector<flexnav::IgtlPeerMessage> messages;
  flexnav::TrackerPoseGate gate;
  flexnav::fuzz::inPieces(data, size, [&](const std::uint8_t* bytes, std::size_t n) {
    messages.clear();
    reader.feed(bytes, n, messages);
    if (reader.heldBytes() > flexnav::kIgtlHeaderBytes + 48 + flexnav::kIgtlMaxV2ExtraBytes) __builtin_trap();
    for (const flexnav::IgtlPeerMessage& m : messages) {
      if (m.header.type != "TRANSFORM" || m.header.name != "BaseToTracker" || m.content.size() != 48) __builtin_trap();
      const auto transform = flexnav::trackerTransformOf(m, 1);
      if (!transform) __builtin_trap();
      // What the gate admits is a pose: finite, within 1 km, a unit quaternion.
      const auto pose = gate.admit(*transform);
      if (pose && (!pose->pose.position_mm.allFinite() || pose->pose.position_mm.norm() > 1e6 ||
                   std::abs(pose->pose.orientation.norm() - 1.0) > 1e-9))
        __builtin_trap();
    }
    if (reader.failed() && reader.error().empty()) __builtin_trap();
  });
  return 0;
}
