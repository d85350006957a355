#pragma once
// BROAD trials (Laidig et al. 2021) as orientation trials: the 9-axis samples, the optical
// reference and the movement flag of each CSV (orientation_csv.h), a folder's in name order.
#include <string>
#include <vector>

#include "core/orientation/orientation_trial.h"

namespace flexnav {

/// Named after the file's stem; throws std::runtime_error as readNineAxis does.
OrientationTrial readBroadTrial(const std::string& csv_path);

/// Every .csv in `folder`, sorted by name; throws std::invalid_argument "FOLDER: no .csv trials".
std::vector<OrientationTrial> readBroadTrials(const std::string& folder);

}  // namespace flexnav
