#pragma once
// A loop forming, as a clinician reads it: the handle goes in but the tip does not follow
// (paradoxical motion). The slips of the sensors (core/shape/path_slip.h) say it: beyond the
// loop they grow together by the length the colon was stretched, at the loop they rise along the
// shaft, before it they stay. Once the most distal sensor's slip stands `report_mm` above the
// lowest it had over the last `window_s` for `confirm_s`, a loop has formed: it began when the slip last stood
// at that low, the tip has lagged the handle by the rise since (at least `min_lag_share` of the
// push meanwhile), and the stretch of shaft where the slips rise is where it formed. It is held until the lag falls below half that (reduced).
#include <deque>
#include <optional>
#include <vector>

namespace flexnav {

struct FormingLoop {
  double began_s = 0.0;                       // the tip last kept up with the handle
  double arc_from_mm = 0.0, arc_to_mm = 0.0;  // where along the shaft the slips rise (10 % to 90 %)
  double tip_lag_mm = 0.0;                    // how far the tip lagged the handle since it began
  double inserted_mm = 0.0;                   // how far the handle pushed the shaft in meanwhile
};

struct FormingLoopSettings {
  double report_mm = 6.0;   // a lag the slips' errors without a loop (up to 5 mm on the simulator) do not reach
  double window_s = 20.0;   // how far back the tip's last keeping up is looked for: a loop forms in seconds, the slips drift over minutes
  double began_within_mm = 0.5;  // or this share of the rise: the slips drift a little before a loop
  double began_within_share = 0.15;
  double confirm_s = 1.0;   // the lag stays above report_mm this long (a blip of the slips does not)
  // and is at least this share of the handle's push since it began: the slips drift by a few per
  // cent of fast pushes (the sensors' tangents lag their motion), a loop takes a large share.
  double min_lag_share = 0.05;
};

class FormingLoopDetector {
 public:
  explicit FormingLoopDetector(const FormingLoopSettings& settings = {}) : settings_(settings) {}

  /// One instant: the sensors' arcs along the shaft, their slips (mm), the insertion depth.
  /// Returns the loop while one is forming or held.
  std::optional<FormingLoop> update(double t_s, double depth_mm, const std::vector<double>& arcs_mm,
                                    const std::vector<double>& slips_mm);

 private:
  struct Instant {
    double t_s, depth_mm;
    std::vector<double> slips_mm;
  };
  std::optional<FormingLoop> begin(const std::vector<double>& arcs_mm);
  /// The loop from the history's first instant (where it began) to its last (now).
  FormingLoop sinceStart(const std::vector<double>& arcs_mm) const;

  FormingLoopSettings settings_;
  std::deque<Instant> history_;  // the last window_s; while a loop is held, from where it began
  bool held_ = false;
  double rising_since_s_ = -1.0;  // when the lag last rose above report_mm (-1: it is below)
};

}  // namespace flexnav
