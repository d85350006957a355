#pragma once
// The demo's scene as a ParaView state: resources/paraview/flexnav_scene.py run in pvpython with
// the FlexNav plugin built beside this program (build/lib/FlexNav/FlexNav.so), so that File >
// Load State in ParaView (the plugin loaded) opens the same scene, with the time controls
// scrubbing the recording.
#include <string>
#include <vector>

namespace flexnav {

struct ParaViewScene {
  std::string recording, transform, plan;
  std::vector<std::string> meshes, bodies;
  double time_s = 1.0;
  std::string state, screenshot, log;  // what to write; pvpython's output goes to `log`
};

/// Empty when the state was written, else why not (no plugin built, no pvpython, its failure).
std::string writeParaViewState(const ParaViewScene& scene);

}  // namespace flexnav
