// Loop events over a run (core/shape/forming_loop_events.h), on slips drawn by hand: a loop whose
// slips rise 10 mm/s from 10 s, reported after the detector's confirmation, and judged against a
// truth whose lag is 2 mm more at every instant.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/shape/forming_loop_events.h"

using namespace flexnav;

namespace {

const std::vector<double> kArcs{0, 100, 200, 300, 400, 500};

// The slips of a loop between shaft arcs 200 and 300: beyond it the slips are `lag_mm`, at it half.
TimedShape shapeAt(double t_s, double lag_mm) {
  TimedShape s;
  s.t_s = t_s;
  for (size_t i = 0; i < kArcs.size(); ++i) s.slips_mm.push_back(i >= 3 ? lag_mm : i == 2 ? 0.5 * lag_mm : 0.0);
  return s;
}

double rising(double t_s, double from_s) { return 10.0 * std::clamp(t_s - from_s, 0.0, 4.0); }

// Every 0.5 s over [0, end_s], the lag `lag(t)`.
template <typename Lag>
std::vector<TimedShape> run(double end_s, Lag lag) {
  std::vector<TimedShape> shapes;
  for (int k = 0; 0.5 * k <= end_s; ++k) shapes.push_back(shapeAt(0.5 * k, lag(0.5 * k)));
  return shapes;
}

}  // namespace

TEST(FormingLoopEvents, ALoopWithAKnownStartAndLagAgainstItsTruth) {
  const auto shapes = run(30.0, [](double t) { return rising(t, 10.0); });
  const LoopTruth truth{9.5, [](double t) { return rising(t, 10.0) + 2.0; }};
  const std::vector<FormingLoopEvent> events = formingLoopEvents(shapes, kArcs, truth);
  ASSERT_EQ(events.size(), 1u);
  const FormingLoopEvent& e = events[0];
  // 10 mm at 11 s passes the detector's 6 mm; held 1 s, it is reported at 12 s, begun where the
  // tip's slip last stood within 3 mm (15 % of the 20 mm rise) of its low: 10 s.
  EXPECT_DOUBLE_EQ(e.reported_s, 12.0);
  EXPECT_DOUBLE_EQ(e.loop.began_s, 10.0);
  EXPECT_DOUBLE_EQ(e.loop.tip_lag_mm, 20.0);
  EXPECT_DOUBLE_EQ(e.loop.arc_from_mm, 100.0);
  EXPECT_DOUBLE_EQ(e.loop.arc_to_mm, 300.0);
  EXPECT_DOUBLE_EQ(e.held_until_s, 30.0);
  EXPECT_DOUBLE_EQ(e.largest_lag_mm, 40.0);
  ASSERT_TRUE(e.true_start_s && e.true_tip_lag_mm && e.true_largest_lag_mm);
  EXPECT_DOUBLE_EQ(*e.true_start_s, 9.5);
  EXPECT_DOUBLE_EQ(*e.true_tip_lag_mm, 22.0);
  EXPECT_DOUBLE_EQ(*e.true_largest_lag_mm, 42.0);
  ASSERT_TRUE(e.lag_error_rms_mm && e.lag_error_max_mm);
  EXPECT_DOUBLE_EQ(*e.lag_error_rms_mm, 2.0);
  EXPECT_DOUBLE_EQ(*e.lag_error_max_mm, 2.0);
}

TEST(FormingLoopEvents, ALoopReducedAndFormedAgainIsTwoEventsAndNoTruthLeavesItsFiguresOut) {
  // The first loop reduced at once at 20 s, the second rising from 30 s.
  const auto shapes = run(40.0, [](double t) { return t < 20.0 ? rising(t, 10.0) : rising(t, 30.0); });
  const std::vector<FormingLoopEvent> events = formingLoopEvents(shapes, kArcs);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_DOUBLE_EQ(events[0].reported_s, 12.0);
  EXPECT_DOUBLE_EQ(events[0].held_until_s, 19.5);
  EXPECT_DOUBLE_EQ(events[1].reported_s, 32.0);
  EXPECT_DOUBLE_EQ(events[1].loop.began_s, 30.0);
  EXPECT_DOUBLE_EQ(events[1].largest_lag_mm, 40.0);
  for (const FormingLoopEvent& e : events) {
    EXPECT_FALSE(e.true_start_s || e.true_tip_lag_mm || e.true_largest_lag_mm);
    EXPECT_FALSE(e.lag_error_rms_mm || e.lag_error_max_mm);
  }
  // Shapes without slips (no path memory) report nothing.
  std::vector<TimedShape> no_slips = shapes;
  for (TimedShape& s : no_slips) s.slips_mm.clear();
  EXPECT_TRUE(formingLoopEvents(no_slips, kArcs).empty());
}
