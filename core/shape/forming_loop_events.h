#pragma once
// Loops forming over a run, as a replay reports them (core/shape/forming_loop.h): each from when
// it is first reported and followed while it is held, and, where the loop's truth is known (a
// simulated one), its start and the tip's lag against the truth's.
#include <functional>
#include <optional>
#include <vector>

#include "core/shape/forming_loop.h"
#include "core/shape/shape_tracker.h"

namespace flexnav {

/// A loop's truth: when it started, and the tip's lag behind the handle at any time (mm).
struct LoopTruth {
  double start_s = 0.0;
  std::function<double(double t_s)> tip_lag_mm;
};

struct FormingLoopEvent {
  double reported_s = 0.0;  // when it was first reported
  FormingLoop loop;         // as reported then
  std::optional<double> true_start_s, true_tip_lag_mm;  // the truth's, when there is one
  // While it was held: until when, the largest lag, and the lag's error against the truth's.
  double held_until_s = 0.0, largest_lag_mm = 0.0;
  std::optional<double> true_largest_lag_mm, lag_error_rms_mm, lag_error_max_mm;
};

/// The loops the shapes' slips along the lumen (TimedShape::slips_mm, at the sensors' `arcs_mm`)
/// report, in time order, each judged against `truth` when given.
std::vector<FormingLoopEvent> formingLoopEvents(const std::vector<TimedShape>& shapes, const std::vector<double>& arcs_mm,
                                                const std::optional<LoopTruth>& truth = std::nullopt);

}  // namespace flexnav
