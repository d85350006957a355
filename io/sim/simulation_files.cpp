#include "io/sim/simulation_files.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"
#include "io/files/csv_rows.h"
#include "io/files/eigen_json.h"
#include "io/files/instrument_json.h"
#include "io/files/pose_csv.h"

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

std::string imuCsv(const SimulationResult& r) {
  CsvRows rows("t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz", r.imu.size());
  for (const ImuSample& s : r.imu) {
    rows.fixed(s.t_s, 6).integer(s.sensor);
    addVector(rows, s.accel_mps2, 7);
    addVector(rows, s.gyro_radps, 7);
    addVector(rows, s.mag_uT, 7);
    rows.endRow();
  }
  return rows.str();
}

std::string posesCsv(const SimulationResult& r) {
  CsvRows rows("t,sensor,x_mm,y_mm,z_mm,qw,qx,qy,qz", r.poses.size());
  for (const TruthPose& p : r.poses) {
    rows.fixed(p.t_s, 6).integer(p.sensor);
    addPoseColumns(rows, p.sensor_to_world);
    rows.endRow();
  }
  return rows.str();
}

std::string centrelinesCsv(const SimulationResult& r) {
  CsvRows rows("t,arc_mm,x_mm,y_mm,z_mm");
  for (const TruthCentreline& c : r.centrelines)
    for (const CentrelinePoint& p : c.points) {
      rows.fixed(c.t_s, 6).fixed(p.arc_mm, 3);
      rows.fixed(p.position_mm.x(), 4).fixed(p.position_mm.y(), 4).fixed(p.position_mm.z(), 4).endRow();
    }
  return rows.str();
}

std::string baseCsv(const SimulationResult& r) { return poseTrackCsv(r.base_poses); }

std::string sensorTruthJson(const SimulationResult& r, const SimulationSettings& settings) {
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
  return j.dump(2) + "\n";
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
  InstrumentConfig started = instrument;
  if (!result.base_poses.empty()) started.base = result.base_poses.front().second;
  // One run's files placed together: a failed run leaves an earlier run's set whole, not mixed.
  OutputFiles outputs;
  outputs.add(files.paths[0]).stream() << imuCsv(result);
  outputs.add(files.paths[1]).stream() << posesCsv(result);
  outputs.add(files.paths[2]).stream() << centrelinesCsv(result);
  outputs.add(files.paths[3]).stream() << baseCsv(result);
  outputs.add(files.paths[4]).stream() << instrumentToJson(started);
  outputs.add(files.paths[5]).stream() << sensorTruthJson(result, settings);
  outputs.commitAll();
  return files;
}

}  // namespace flexnav
