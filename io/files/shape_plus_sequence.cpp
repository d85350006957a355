#include "io/files/shape_plus_sequence.h"

#include "core/shape/centreline_poses.h"
#include "io/files/text_format.h"

namespace flexnav {

PlusSequence plusSequenceOfShapes(const std::vector<TimedShape>& shapes, const std::vector<double>& sensor_arcs_mm) {
  PlusSequence s;
  auto& base = s.transforms["BaseToTracker"];
  std::vector<std::string> names;
  for (size_t i = 0; i < sensor_arcs_mm.size(); ++i) names.push_back(formatted("Sensor%02zuToTracker", i));
  for (const TimedShape& shape : shapes) {
    const std::vector<Eigen::Matrix4d> poses = sensorPoses(shape.shape, sensor_arcs_mm);
    s.timestamps_s.push_back(shape.t_s);
    base.push_back(basePose(shape.shape));
    for (size_t i = 0; i < poses.size(); ++i) {
      s.transforms[names[i]].push_back(poses[i]);
      s.invalid[names[i]].push_back(!shape.quality.trusted);
    }
  }
  return s;
}

}  // namespace flexnav
