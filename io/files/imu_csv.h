#pragma once
// Sample columns out of CSV tables: any three named columns as 3-vectors, and the IMU chain
// layout t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz (s, m/s^2, rad/s, uT) grouped by sensor.
#include <map>
#include <string>
#include <vector>

#include "core/common/raw_counts.h"
#include "core/common/samples.h"
#include "io/files/csv_table.h"

namespace flexnav {

/// Rows of three columns, e.g. {"ax", "ay", "az"}; throws naming missing or non-numeric columns.
std::vector<Eigen::Vector3d> readTriads(const CsvTable& table, const std::vector<std::string>& columns);

/// The chain's samples per sensor id, in file order; throws on missing columns.
std::map<int, std::vector<ImuSample>> readImuChain(const CsvTable& table);

/// Marks the samples (raw, physical units) read at their range's end for the sensors' `scale`.
void markClipped(std::map<int, std::vector<ImuSample>>& chain, const RawScale& scale);

}  // namespace flexnav
