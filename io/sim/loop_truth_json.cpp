#include "io/sim/loop_truth_json.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/files/atomic_file.h"

namespace flexnav {

std::string writeLoopTruth(const std::string& folder, const LoopFormingInsertionMotion& loop, double every_s) {
  const LoopFormation& l = loop.loop();
  nlohmann::json truth = {{"from_mm", l.from_mm}, {"to_mm", l.to_mm}, {"bulge_mm", l.bulge_mm},
                          {"start_s", l.start_s}, {"peak_s", l.peak_s}, {"relaxed_s", l.relaxed_s}};
  nlohmann::json samples = nlohmann::json::array();
  const auto steps = static_cast<long>(loop.duration_s() / every_s);
  for (long k = 0; k <= steps; ++k) {
    const double t = k * every_s;
    samples.push_back({{"t", t}, {"bulge_mm", loop.bulge_mm(t)}, {"extra_length_mm", loop.extraLength_mm(t)},
                       {"tip_lag_mm", loop.tipLag_mm(t)}, {"tip_path_arc_mm", loop.tipPathArc_mm(t)},
                       {"shaft_depth_mm", loop.shaftDepth_mm(t)}});
  }
  truth["samples"] = std::move(samples);
  AtomicFile file((std::filesystem::path(folder) / "truth_loop.json").string());
  file.stream() << truth.dump(1) << "\n";
  file.commit();
  return file.path();
}

}  // namespace flexnav
