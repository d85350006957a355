#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/sim/chain_simulator.h"
#include "core/sim/scenarios.h"
#include "io/files/csv_table.h"
#include "io/files/instrument_json.h"
#include "io/sim/simulation_files.h"

using namespace flexnav;
namespace fs = std::filesystem;

TEST(SimulationFiles, WritesEveryFileWithTheRightRowsAndColumns) {
  const InstrumentConfig scope = makeUniformChain("t", 500, 10, 5, 100, 50);
  const auto motion = makeCradleScenario(scope, 10.0, 30.0, 4);
  SimulationSettings settings;
  settings.rate_hz = 20.0;
  settings.centreline_every_s = 2.5;
  const SimulationResult r = simulateChain(*motion, scope, settings);
  const fs::path dir = fs::temp_directory_path() / ("flexnav_sim_" + std::to_string(::getpid()));
  const SimulationFiles files = writeSimulation(dir.string(), r, scope, settings);
  ASSERT_EQ(files.paths.size(), 6u);
  for (const auto& p : files.paths) EXPECT_TRUE(fs::exists(p)) << p;

  const CsvTable imu = CsvTable::read((dir / "imu.csv").string());
  EXPECT_EQ(imu.rows(), 201u * 5u);
  imu.columns({"t", "sensor", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"});
  EXPECT_NEAR(imu.value(5 * 20 + 2, imu.column("t")), 1.0, 1e-9);
  EXPECT_EQ(imu.value(5 * 20 + 2, imu.column("sensor")), 2.0);
  EXPECT_NEAR(imu.value(7, imu.column("az")), r.imu[7].accel_mps2.z(), 1e-5);

  const CsvTable poses = CsvTable::read((dir / "truth_poses.csv").string());
  EXPECT_EQ(poses.rows(), 201u * 5u);
  poses.columns({"t", "sensor", "x_mm", "y_mm", "z_mm", "qw", "qx", "qy", "qz"});
  const CsvTable line = CsvTable::read((dir / "truth_centreline.csv").string());
  EXPECT_EQ(line.rows(), 5u * 501u);  // t = 0, 2.5, 5, 7.5, 10 s; arcs 0..500 mm every 1 mm
  EXPECT_DOUBLE_EQ(line.value(500, line.column("arc_mm")), 500.0);
  const CsvTable base = CsvTable::read((dir / "base.csv").string());
  EXPECT_EQ(base.rows(), 201u);
  base.columns({"t", "x", "y", "z", "qw", "qx", "qy", "qz"});

  EXPECT_EQ(readInstrumentJson((dir / "instrument.json").string()).sensors.size(), 5u);
  std::ifstream truth(dir / "truth_sensors.json");
  const auto j = nlohmann::json::parse(truth);
  ASSERT_EQ(j.at("sensors").size(), 5u);
  const double bias_y = j["sensors"][3]["gyro"]["bias_radps"][1];
  EXPECT_NEAR(bias_y, r.sensor_errors[3].gyro_bias_radps.y(), 1e-12);
  fs::remove_all(dir);
}

TEST(SimulationFiles, ARunThatFailsLeavesTheEarlierRunsFilesWhole) {
  const InstrumentConfig scope = makeUniformChain("t", 500, 10, 5, 100, 50);
  const auto motion = makeCradleScenario(scope, 10.0, 30.0, 4);
  SimulationSettings settings;
  settings.rate_hz = 20.0;
  const SimulationResult r = simulateChain(*motion, scope, settings);
  const fs::path dir = fs::temp_directory_path() / ("flexnav_sim_fail_" + std::to_string(::getpid()));
  fs::create_directories(dir / "truth_sensors.json");  // the last file cannot be written
  std::ofstream(dir / "imu.csv") << "an earlier run\n";
  EXPECT_THROW(writeSimulation(dir.string(), r, scope, settings), std::runtime_error);
  std::ifstream earlier(dir / "imu.csv");
  std::string line;
  std::getline(earlier, line);
  EXPECT_EQ(line, "an earlier run");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);  // no temporary left
  fs::remove_all(dir);
}
