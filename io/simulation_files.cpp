#include "io/simulation_files.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/eigen_json.h"
#include "io/instrument_json.h"
#include "io/text_format.h"

namespace flexnav {

namespace {

void writePoseColumns(std::ostream& out, const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  out << formatted("%.4f,%.4f,%.4f,%.9f,%.9f,%.9f,%.9f", p.position_mm.x(), p.position_mm.y(),
                   p.position_mm.z(), q.w(), q.x(), q.y(), q.z());
}

void writeImu(const std::string& path, const SimulationResult& r) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n";
  for (const ImuSample& s : r.imu)
    out << formatted("%.6f,%d,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g,%.7g\n", s.t_s, s.sensor,
                     s.accel_mps2.x(), s.accel_mps2.y(), s.accel_mps2.z(), s.gyro_radps.x(),
                     s.gyro_radps.y(), s.gyro_radps.z(), s.mag_uT.x(), s.mag_uT.y(), s.mag_uT.z());
  file.commit();
}

void writePoses(const std::string& path, const SimulationResult& r) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,sensor,x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
  for (const TruthPose& p : r.poses) {
    out << formatted("%.6f,%d,", p.t_s, p.sensor);
    writePoseColumns(out, p.sensor_to_world);
    out << '\n';
  }
  file.commit();
}

void writeCentrelines(const std::string& path, const SimulationResult& r) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,arc_mm,x_mm,y_mm,z_mm\n";
  for (const TruthCentreline& c : r.centrelines)
    for (const CentrelinePoint& p : c.points)
      out << formatted("%.6f,%.3f,%.4f,%.4f,%.4f\n", c.t_s, p.arc_mm, p.position_mm.x(),
                       p.position_mm.y(), p.position_mm.z());
  file.commit();
}

void writeBase(const std::string& path, const SimulationResult& r) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "t,x,y,z,qw,qx,qy,qz\n";
  for (const auto& [t, pose] : r.base_poses) {
    out << formatted("%.6f,", t);
    writePoseColumns(out, pose);
    out << '\n';
  }
  file.commit();
}

void writeSensorTruth(const std::string& path, const SimulationResult& r,
                      const SimulationSettings& settings) {
  nlohmann::json sensors = nlohmann::json::array();
  for (const SensorErrorTruth& e : r.sensor_errors)
    sensors.push_back({{"id", e.sensor},
                       {"accel", {{"matrix", matrixJson(e.accel_matrix)}, {"bias_mps2", vectorJson(e.accel_bias_mps2)}}},
                       {"gyro", {{"matrix", matrixJson(e.gyro_matrix)}, {"bias_radps", vectorJson(e.gyro_bias_radps)}}},
                       {"mag", {{"matrix", matrixJson(e.mag_matrix)}, {"bias_uT", vectorJson(e.mag_bias_uT)}}}});
  const nlohmann::json j = {
      {"model", "raw = matrix * truth + bias (+ bias walk + noise, then int16 quantisation)"},
      {"rate_hz", settings.rate_hz},
      {"seed", settings.seed},
      {"gravity_mps2", settings.earth.gravity_mps2},
      {"field_uT", settings.earth.field_uT},
      {"dip_deg", settings.earth.dip_deg},
      {"saturated_samples", r.saturated_samples},
      {"sensors", sensors}};
  writeFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace

SimulationFiles writeSimulation(const std::string& folder, const SimulationResult& result,
                                const InstrumentConfig& instrument,
                                const SimulationSettings& settings) {
  prepareOutputFolder(folder);
  const auto at = [&folder](const char* name) { return (std::filesystem::path(folder) / name).string(); };
  SimulationFiles files;
  files.paths = {at("imu.csv"), at("truth_poses.csv"), at("truth_centreline.csv"), at("base.csv"),
                 at("instrument.json"), at("truth_sensors.json")};
  writeImu(files.paths[0], result);
  writePoses(files.paths[1], result);
  writeCentrelines(files.paths[2], result);
  writeBase(files.paths[3], result);
  InstrumentConfig started = instrument;
  if (!result.base_poses.empty()) started.base = result.base_poses.front().second;
  writeFileAtomically(files.paths[4], instrumentToJson(started));
  writeSensorTruth(files.paths[5], result, settings);
  return files;
}

}  // namespace flexnav
