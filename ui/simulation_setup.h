#pragma once
// Options shared by `simulate` and `demo`: which scenario, which instrument, which noise.
#include <cmath>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/common/instrument.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/instrument_motion.h"

namespace flexnav {

struct SimulationOptions {
  std::string scenario = "insertion";
  std::string instrument_path;  // empty: the embedded demo colonoscope
  std::string path_path;        // empty: the embedded colon midline
  double seconds = 60.0;
  double min_bend_radius_mm = 30.0;
  std::string noise = "datasheet";
  SimulationSettings settings;
  double truth_every_ms = 500.0;
  double bend_further = 0.0;  // insertion: extra relative curvature of the path while the instrument is in it
  std::string twist = "handle";
  double entry_pitch_deg = std::nan("");  // insertion: the path turned so that it enters this steeply (NaN: as it is)  // insertion: the handle twisted as endoscopists do (handle), or not (none)
};

/// Adds --scenario, --instrument, --path, --seconds, --rate, --seed, --noise, ... to `command`.
void addSimulationOptions(CLI::App& command, SimulationOptions& options);

struct PreparedSimulation {
  InstrumentConfig instrument;
  std::unique_ptr<InstrumentMotion> motion;
  SimulationSettings settings;
  std::string description;  // one line for the user: scenario, path smoothing
};

PreparedSimulation prepareSimulation(const SimulationOptions& options);

/// Runs it, with a progress line on stderr when that is a terminal.
SimulationResult runWithProgress(const PreparedSimulation& simulation);

}  // namespace flexnav
