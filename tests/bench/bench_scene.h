#pragma once
// The render benchmarks' scene: the 100k-triangle CT colon with its midline as the plan, and an
// instrument lying along the plan, a new shape every frame.
#include <string>

#include "core/geometry/polyline.h"
#include "ui/render/scene_instant.h"

namespace flexnav::bench {

const std::string kAnatomy = FLEXNAV_SOURCE_DIR "/resources/anatomy/EdinGCA_3D_00090/";
const std::string kColon = kAnatomy + "large_intestine_100k.stl";
const std::string kColonPlan = kAnatomy + "large_intestine_path.json";

// 800 mm of instrument lying `advanced_mm` along the plan, a bead every 50 mm: a new shape every
// frame, of one length (as an instrument's is).
inline SceneInstant lyingAlong(const Polyline& plan, double advanced_mm) {
  const Polyline along = resampleUniform(plan, 5.0);
  const size_t points = 161, first = static_cast<size_t>(advanced_mm / 5.0) % (along.size() - points);
  SceneInstant frame;
  frame.centreline_mm.assign(along.begin() + static_cast<long>(first), along.begin() + static_cast<long>(first + points));
  for (size_t i = 0; i < points; i += 10) frame.sensors_mm.push_back(frame.centreline_mm[i]);
  frame.caption = "FlexNav  t = " + std::to_string(advanced_mm / 20.0) + " s";
  return frame;
}

}  // namespace flexnav::bench
