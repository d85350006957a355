#pragma once
// The demo's run: the main job on the embedded default, the whole system end to end, in six
// steps (ui/demo/demo_run.cpp says which).
#include <string>

#include "ui/common/simulation_setup.h"

namespace flexnav {

/// What `flexnav demo` takes beside the simulation's options.
struct DemoOptions {
  std::string out = "out/demo";
  double speed = 1.0;
  int frames = 6;
  int width = 1280;
  int height = 960;
  bool video = true;
};

/// Runs the six steps into `demo.out`; throws std::invalid_argument for options the demo cannot
/// honour and std::runtime_error when a step fails.
void runDemo(const SimulationOptions& sim_options, const DemoOptions& demo);

}  // namespace flexnav
