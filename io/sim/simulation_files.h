#pragma once
// Writes a simulation to a folder:
//   imu.csv              t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz   (s, m/s^2, rad/s, uT)
//   truth_poses.csv      t,sensor,x_mm,y_mm,z_mm,qw,qx,qy,qz  (sensor to world)
//   truth_centreline.csv t,arc_mm,x_mm,y_mm,z_mm
//   base.csv             t,x,y,z,qw,qx,qy,qz                  (arc 0, mm)
//   instrument.json      the instrument, with its base pose at t = 0
//   truth_sensors.json   each sensor's drawn error parameters (calibration ground truth)
// Every file is written atomically.
#include <string>
#include <vector>

#include "core/common/instrument.h"
#include "core/sim/chain_simulator.h"

namespace flexnav {

struct SimulationFiles {
  std::vector<std::string> paths;
};

SimulationFiles writeSimulation(const std::string& folder, const SimulationResult& result,
                                const InstrumentConfig& instrument,
                                const SimulationSettings& settings);

}  // namespace flexnav
