#pragma once
// Options shared by `simulate` and `demo`: which scenario, which instrument, which noise.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/common/instrument.h"
#include "core/sim/chain_simulator.h"
#include "core/sim/instrument_motion.h"
#include "core/sim/loop_forming_insertion.h"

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
  std::string twist = "handle";            // insertion: the handle twisted as endoscopists do (handle), or not (none)
  double entry_pitch_deg = std::nan("");  // insertion: the path turned so that it enters this steeply (NaN: as it is)
  double loop_bulge_mm = 0.0;             // insertion: a loop forms, its stretch pushed this far sideways (0: none)
  std::vector<double> loop_stretch_mm = {200.0, 420.0};  // its path arc from, to
  std::vector<double> loop_times_s;       // when it starts, peaks and has relaxed (empty: 1/3, 0.48 and 0.75 of the run)
};

/// Adds --scenario, --instrument, --path, --seconds, --rate, --seed, --noise, ... to `command`.
void addSimulationOptions(CLI::App& command, SimulationOptions& options);

struct PreparedSimulation {
  InstrumentConfig instrument;
  std::unique_ptr<InstrumentMotion> motion;
  SimulationSettings settings;
  std::string description;  // one line for the user: scenario, path smoothing
  const LoopFormingInsertionMotion* loop = nullptr;  // within `motion`, when a loop forms
};

PreparedSimulation prepareSimulation(const SimulationOptions& options);

/// Runs it, with a progress line on stderr when that is a terminal.
SimulationResult runWithProgress(const PreparedSimulation& simulation);

}  // namespace flexnav
