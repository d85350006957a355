#include "core/shape/forming_loop_events.h"

#include <algorithm>
#include <cmath>

#include "core/shape/shape_loops.h"

namespace flexnav {

namespace {

FormingLoopEvent reportedEvent(double t_s, const FormingLoop& loop, const std::optional<LoopTruth>& truth) {
  FormingLoopEvent e;
  e.reported_s = t_s;
  e.loop = loop;
  if (truth) {
    e.true_start_s = truth->start_s;
    e.true_tip_lag_mm = truth->tip_lag_mm(t_s);
  }
  return e;
}

}  // namespace

std::vector<FormingLoopEvent> formingLoopEvents(const std::vector<TimedShape>& shapes, const std::vector<double>& arcs_mm,
                                                const std::optional<LoopTruth>& truth) {
  std::vector<FormingLoopEvent> events;
  const std::vector<std::optional<FormingLoop>> forming = formingLoopsOf(shapes, arcs_mm);
  double squares = 0.0;  // of the lag's errors while the last event is held
  int held = 0;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const TimedShape& s = shapes[i];
    const std::optional<FormingLoop>& loop = forming[i];
    if (!loop) continue;
    if (events.empty() || events.back().loop.began_s != loop->began_s) {
      events.push_back(reportedEvent(s.t_s, *loop, truth));
      squares = 0.0;
      held = 0;
    }
    FormingLoopEvent& e = events.back();
    e.held_until_s = s.t_s;
    e.largest_lag_mm = std::max(e.largest_lag_mm, loop->tip_lag_mm);
    if (!truth) continue;
    const double true_lag = truth->tip_lag_mm(s.t_s), error = std::abs(loop->tip_lag_mm - true_lag);
    e.true_largest_lag_mm = std::max(e.true_largest_lag_mm.value_or(0.0), true_lag);
    e.lag_error_max_mm = std::max(e.lag_error_max_mm.value_or(0.0), error);
    squares += error * error;
    e.lag_error_rms_mm = std::sqrt(squares / ++held);
  }
  return events;
}

}  // namespace flexnav
