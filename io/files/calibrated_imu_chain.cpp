#include "io/files/calibrated_imu_chain.h"

#include "core/calibration/sensor_calibration.h"
#include "io/files/calibration_json.h"
#include "io/files/csv_table.h"
#include "io/files/imu_csv.h"
#include "io/files/raw_scale_json.h"

namespace flexnav {

std::map<int, std::vector<ImuSample>> readCalibratedImuChain(const std::string& imu_csv, const std::string& instrument_path,
                                                             const std::string& calibration_path) {
  auto samples = readImuChain(CsvTable::read(imu_csv));
  markClipped(samples, rawScaleOfInstrumentFile(instrument_path));
  if (calibration_path.empty()) return samples;
  return applyCalibration(readChainCalibration(calibration_path), std::move(samples));
}

bool calibratesSamples(const std::string& calibration_path) {
  return !calibration_path.empty() && changesSamples(readChainCalibration(calibration_path));
}

}  // namespace flexnav
