#include "io/files/simulation_files.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/csv_rows.h"
#include "io/files/eigen_json.h"
#include "io/files/instrument_json.h"

namespace flexnav {

namespace {

void addPoseColumns(CsvRows& rows, const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  rows.fixed(p.position_mm.x(), 4).fixed(p.position_mm.y(), 4).fixed(p.position_mm.z(), 4);
  rows.fixed(q.w(), 9).fixed(q.x(), 9).fixed(q.y(), 9).fixed(q.z(), 9);
}

void addVector(CsvRows& rows, const Eigen::Vector3d& v, int digits) {
  rows.general(v.x(), digits).general(v.y(), digits).general(v.z(), digits);
}

void writeImu(const std::string& path, const SimulationResult& r) {
  CsvRows rows("t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz", r.imu.size());
  for (const ImuSample& s : r.imu) {
    rows.fixed(s.t_s, 6).integer(s.sensor);
    addVector(rows, s.accel_mps2, 7);
    addVector(rows, s.gyro_radps, 7);
    addVector(rows, s.mag_uT, 7);
    rows.endRow();
  }
  writeFileAtomically(path, rows.str());
}

void writePoses(const std::string& path, const SimulationResult& r) {
  CsvRows rows("t,sensor,x_mm,y_mm,z_mm,qw,qx,qy,qz", r.poses.size());
  for (const TruthPose& p : r.poses) {
    rows.fixed(p.t_s, 6).integer(p.sensor);
    addPoseColumns(rows, p.sensor_to_world);
    rows.endRow();
  }
  writeFileAtomically(path, rows.str());
}

void writeCentrelines(const std::string& path, const SimulationResult& r) {
  CsvRows rows("t,arc_mm,x_mm,y_mm,z_mm");
  for (const TruthCentreline& c : r.centrelines)
    for (const CentrelinePoint& p : c.points) {
      rows.fixed(c.t_s, 6).fixed(p.arc_mm, 3);
      rows.fixed(p.position_mm.x(), 4).fixed(p.position_mm.y(), 4).fixed(p.position_mm.z(), 4).endRow();
    }
  writeFileAtomically(path, rows.str());
}

void writeBase(const std::string& path, const SimulationResult& r) {
  CsvRows rows("t,x,y,z,qw,qx,qy,qz", r.base_poses.size());
  for (const auto& [t, pose] : r.base_poses) {
    rows.fixed(t, 6);
    addPoseColumns(rows, pose);
    rows.endRow();
  }
  writeFileAtomically(path, rows.str());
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
