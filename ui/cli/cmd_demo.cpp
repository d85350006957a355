// flexnav demo: the demo's options (ui/demo/demo_run.h runs it).
#include <memory>

#include "ui/cli/commands.h"
#include "ui/demo/demo_run.h"

namespace flexnav {

namespace {

constexpr double kDemoLoopBulge_mm = 34.0;  // the sigmoid pushed sideways: the path 44 mm longer at the peak

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto sim_options = std::make_shared<SimulationOptions>();
  sim_options->seconds = 120.0;
  sim_options->loop_bulge_mm = kDemoLoopBulge_mm;
  auto demo = std::make_shared<DemoOptions>();
  CLI::App* c = app.add_subcommand(
      "demo", "The main job on the embedded default, the whole system end to end: simulate the demo colonoscope\n"
      "(1.6 m, 32 IMUs) entering the CT-derived colon, its handle twisted, a loop forming in the sigmoid and\n"
      "relaxing (--loop-bulge-mm 0: none; the colon is drawn where the loop pushes it); calibrate its\n"
      "sensors from a simulated calibration session streamed through the device and recorded; register the cradle (ArUco markers in the stereo\n"
      "camera) and the patient (skin fiducials from the tracked stylus over a pty) in the tracker's frame;\n"
      "stream the procedure through the live path (the virtual microcontroller on a pseudo-terminal, the\n"
      "handle's pose from the simulated optical tracker over OpenIGTLink, recorded together); judge the\n"
      "live shape and the replayed one against the truth; render the replay inside the translucent colon\n"
      "to key frames and a video. Writes report.json and summary.txt with every figure, and where each file is");
  addSimulationOptions(*c, *sim_options);
  c->add_option("--out", demo->out, "output folder")->capture_default_str();
  c->add_option("--speed", demo->speed, "the procedure streams through the device this many times faster than real time")
      ->check(CLI::Range(0.1, 50.0))->capture_default_str();
  c->add_option("--frames", demo->frames, "key frames to render, evenly over the procedure")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  c->add_option("--width", demo->width, "picture width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->add_option("--height", demo->height, "picture height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  c->add_flag("!--no-video", demo->video, "no replay video (replay.mp4, H.264 by libx264, every shape at 8 fps: 4x real time)");
  c->callback([sim_options, demo] { runDemo(*sim_options, *demo); });
}

}  // namespace flexnav
