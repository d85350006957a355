#include "io/files/broad_trials.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "io/files/orientation_csv.h"

namespace flexnav {

OrientationTrial readBroadTrial(const std::string& csv_path) {
  const CsvTable table = CsvTable::read(csv_path);
  OrientationReference ref = readOrientationReference(table);
  return {std::filesystem::path(csv_path).stem().string(), readNineAxis(table), std::move(ref.orientation),
          std::move(ref.counts)};
}

std::vector<OrientationTrial> readBroadTrials(const std::string& folder) {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".csv") paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  if (paths.empty()) throw std::invalid_argument(folder + ": no .csv trials");
  std::vector<OrientationTrial> trials;
  for (const auto& p : paths) trials.push_back(readBroadTrial(p.string()));
  return trials;
}

}  // namespace flexnav
