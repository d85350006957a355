#include "core/shape/look_ahead_tracker.h"

#include <algorithm>
#include <stdexcept>

namespace flexnav {

namespace {
// The backward memory is rebuilt for every shape; observations this far apart keep it cheap and
// still leave several per 5 mm cell at insertion speeds (30 mm/s: 1.5 mm apart).
constexpr double kObservationStep_s = 0.05;
}  // namespace

LookAheadTracker::LookAheadTracker(const InstrumentConfig& instrument, const ShapePipelineSettings& settings)
    : arcs_mm_(instrument.sensorArcs_mm()), length_mm_(instrument.length_mm), settings_(settings),
      tracker_(instrument, settings) {
  if (!(settings.look_ahead_s > 0.0)) throw std::invalid_argument("the look-ahead must be positive");
  if (!tracker_.remembers()) throw std::invalid_argument("the look-ahead needs the smooth shape with the path memory");
}

std::vector<TimedShape> LookAheadTracker::push(const std::vector<ImuSample>& samples, const Pose& base, double period_s,
                                               bool last) {
  std::vector<TimedShape> ready;
  const std::optional<ShapeInstant> instant = tracker_.advance(samples, base, period_s, last);
  if (instant) {
    if (observations_.empty() || instant->t_s - observations_.back().t_s >= kObservationStep_s - 1e-9 || last)
      observations_.push_back({instant->t_s, instant->depth_mm, instant->tangents});
    if (tracker_.due(instant->t_s)) waiting_.push_back({*instant, tracker_.remembered(*instant)});
    giveReady(instant->t_s, last, ready);
  } else if (last) {
    giveReady(0.0, true, ready);
  }
  return ready;
}

// The backward memory runs from the newest observation back in time (its clock reversed, so
// that it fades and forgets as the forward one does) and is read at each ready instant.
void LookAheadTracker::giveReady(double newest_s, bool all, std::vector<TimedShape>& ready) {
  size_t count = 0;
  while (count < waiting_.size() && (all || waiting_[count].instant.t_s <= newest_s - settings_.look_ahead_s)) ++count;
  if (count == 0) return;
  PathMemory after(settings_.memory);
  auto next = observations_.rbegin();
  std::vector<TimedShape> newest_first;
  for (size_t k = count; k-- > 0;) {
    const ShapeInstant& instant = waiting_[k].instant;
    for (; next != observations_.rend() && next->t_s > instant.t_s + 1e-9; ++next)
      after.observe(-next->t_s, next->depth_mm, arcs_mm_, next->tangents);
    const std::vector<WeightedTangent> held_after = after.along(-instant.t_s, instant.depth_mm, length_mm_, arcs_mm_);
    newest_first.push_back(
        tracker_.shapeAt(instant, combineHeld(waiting_[k].held_before, held_after, settings_.memory.weight)));
  }
  ready.insert(ready.end(), newest_first.rbegin(), newest_first.rend());
  waiting_.erase(waiting_.begin(), waiting_.begin() + static_cast<long>(count));
  const double keep_from = waiting_.empty() ? newest_s : waiting_.front().instant.t_s;
  while (!observations_.empty() && observations_.front().t_s < keep_from - 1e-9) observations_.pop_front();
}

}  // namespace flexnav
