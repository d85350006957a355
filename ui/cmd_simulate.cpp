// flexnav simulate: an IMU chain on a moving instrument, with ground truth.
#include <iostream>
#include <memory>

#include "io/atomic_file.h"
#include "io/simulation_files.h"
#include "ui/commands.h"
#include "ui/simulation_setup.h"

namespace flexnav {

void addSimulateCommand(CLI::App& app) {
  auto options = std::make_shared<SimulationOptions>();
  auto out = std::make_shared<std::string>("out/sim");
  CLI::App* c = app.add_subcommand(
      "simulate", "Simulate the IMU chain of a moving instrument and write it with ground truth:\n"
      "imu.csv, truth_poses.csv, truth_centreline.csv (every 1 mm), base.csv, instrument.json,\n"
      "truth_sensors.json");
  addSimulationOptions(*c, *options);
  c->add_option("--out", *out, "output folder")->capture_default_str();
  c->callback([options, out] {
    const PreparedSimulation sim = prepareSimulation(*options);
    prepareOutputFolder(*out);
    std::cout << sim.description << "\n";
    const SimulationResult result = runWithProgress(sim);
    const SimulationFiles files = writeSimulation(*out, result, sim.instrument, sim.settings);
    std::cout << result.sample_times << " samples x " << sim.instrument.sensors.size()
              << " sensors at " << sim.settings.rate_hz << " Hz, " << result.saturated_samples
              << " saturated\n";
    for (const auto& path : files.paths) std::cout << "wrote " << path << "\n";
  });
}

}  // namespace flexnav
