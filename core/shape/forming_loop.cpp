#include "core/shape/forming_loop.h"

#include <algorithm>
#include <utility>

namespace flexnav {

namespace {

// Where along the shaft the slips rise from `low` (as they stood when the loop began) by 10 %
// and 90 % of the tip's rise.
std::pair<double, double> risingStretch(const std::vector<double>& arcs_mm, const std::vector<double>& now,
                                        const std::vector<double>& low, double rise) {
  double from = arcs_mm.front(), to = arcs_mm.back();
  for (size_t i = 0; i < arcs_mm.size(); ++i)
    if (now[i] - low[i] < 0.1 * rise) from = arcs_mm[i];
  for (size_t i = arcs_mm.size(); i-- > 0;)
    if (now[i] - low[i] > 0.9 * rise) to = arcs_mm[i];
  return {from, std::max(from, to)};
}

// The distal sensors' slip: the mean of the last three (100 mm of a 50 mm chain), whose
// registration errors are their own.
double tipSlip(const std::vector<double>& slips_mm) {
  const size_t n = std::min<size_t>(3, slips_mm.size());
  double sum = 0.0;
  for (size_t i = slips_mm.size() - n; i < slips_mm.size(); ++i) sum += slips_mm[i];
  return sum / n;
}

}  // namespace

std::optional<FormingLoop> FormingLoopDetector::update(double t_s, double depth_mm, const std::vector<double>& arcs_mm,
                                                       const std::vector<double>& slips_mm) {
  if (slips_mm.empty() || slips_mm.size() != arcs_mm.size()) return std::nullopt;
  history_.push_back({t_s, depth_mm, slips_mm});
  if (!held_) return begin(arcs_mm);
  history_.erase(history_.begin() + 1, history_.end() - 1);  // the start and now are all it needs
  const FormingLoop loop = sinceStart(arcs_mm);
  if (loop.tip_lag_mm < 0.5 * settings_.report_mm) {  // reduced: look for the next one from here
    held_ = false;
    history_.pop_front();
    return std::nullopt;
  }
  return loop;
}

FormingLoop FormingLoopDetector::sinceStart(const std::vector<double>& arcs_mm) const {
  const Instant& start = history_.front();
  const Instant& now = history_.back();
  const double lag = tipSlip(now.slips_mm) - tipSlip(start.slips_mm);
  const auto [from, to] = risingStretch(arcs_mm, now.slips_mm, start.slips_mm, lag);
  return FormingLoop{start.t_s, from, to, lag, now.depth_mm - start.depth_mm};
}

std::optional<FormingLoop> FormingLoopDetector::begin(const std::vector<double>& arcs_mm) {
  const double now_s = history_.back().t_s;
  while (history_.front().t_s < now_s - settings_.window_s) history_.pop_front();
  const double low = tipSlip(std::min_element(history_.begin(), history_.end(), [](const Instant& a, const Instant& b) {
                               return tipSlip(a.slips_mm) < tipSlip(b.slips_mm);
                             })->slips_mm);
  // The last instant the tip stood near its low: there the loop began.
  const double rise = tipSlip(history_.back().slips_mm) - low;
  const double near = std::max(settings_.began_within_mm, settings_.began_within_share * rise);
  const auto began = std::find_if(history_.rbegin(), history_.rend(), [&](const Instant& i) {
    return tipSlip(i.slips_mm) <= low + near;
  });
  const double pushed = std::abs(history_.back().depth_mm - began->depth_mm);
  if (rise < settings_.report_mm || rise < settings_.min_lag_share * pushed) {
    rising_since_s_ = -1.0;
    return std::nullopt;
  }
  if (rising_since_s_ < 0.0) rising_since_s_ = now_s;
  if (now_s - rising_since_s_ < settings_.confirm_s) return std::nullopt;
  rising_since_s_ = -1.0;
  history_.erase(history_.begin(), began.base() - 1);
  held_ = true;
  return sinceStart(arcs_mm);
}

}  // namespace flexnav
