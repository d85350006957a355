#include "core/orientation/ahrs_candidates.h"

#include <algorithm>
#include <sstream>

namespace flexnav {

std::vector<CandidateConstant> ahrsCandidateGrid() {
  return {
      {"tau_mag_s", &AhrsSettings::tau_mag_s, {9.0, 15.0, 25.0}},         // VQF's 9 s, today's 15 s, slower
      {"mag_delay_s", &AhrsSettings::mag_delay_s, {0.0, 0.0126}},         // none, or BROAD's measured 12.6 ms
      {"rest_s", &AhrsSettings::rest_s, {1.0, 1.5}},                      // today's, VQF's restMinT
  };
}

std::vector<CandidateConstant> ahrsWideCandidateGrid() {
  std::vector<CandidateConstant> grid = ahrsCandidateGrid();
  grid.push_back({"rest_turn_deg", &AhrsSettings::rest_turn_deg, {0.2, 0.3, 0.5}});
  grid.push_back({"rest_field_sigmas", &AhrsSettings::rest_field_sigmas, {3.0, 5.0, 8.0}});
  return grid;
}

std::vector<AhrsSettings> candidateSettings(const std::vector<CandidateConstant>& grid, const AhrsSettings& base) {
  std::vector<AhrsSettings> sets{base};
  for (const CandidateConstant& c : grid) {
    std::vector<double> values{base.*c.member};  // base's value first, whether the grid lists it or not
    for (double v : c.values)
      if (v != values.front()) values.push_back(v);
    std::vector<AhrsSettings> next;
    for (const AhrsSettings& s : sets)
      for (double v : values) {
        next.push_back(s);
        next.back().*c.member = v;
      }
    sets = std::move(next);
  }
  return sets;
}

std::string describeCandidate(const std::vector<CandidateConstant>& grid, const AhrsSettings& settings) {
  std::ostringstream out;
  for (size_t i = 0; i < grid.size(); ++i) out << (i ? ", " : "") << grid[i].name << " " << settings.*grid[i].member;
  return out.str();
}

std::vector<int> timesKeepingBase(const std::vector<CandidateConstant>& grid, const std::vector<AhrsSettings>& chosen,
                                  const AhrsSettings& base) {
  std::vector<int> kept;
  for (const CandidateConstant& c : grid)
    kept.push_back(static_cast<int>(std::count_if(chosen.begin(), chosen.end(),
                                                  [&](const AhrsSettings& s) { return s.*c.member == base.*c.member; })));
  return kept;
}

}  // namespace flexnav
