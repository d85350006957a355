// Where each client's states spent their time: the spread (p50, p99, max) of known samples; one
// client's figures over all its states or only the newer ones; the timings taken from a server
// in pieces gathered per client, the pipeline and total over every client's states.
#include <gtest/gtest.h>

#include <numeric>

#include "io/igtl/igtl_client_latency.h"

using namespace flexnav;

namespace {

// State i: pipeline 100 + i, wait 10 * i, send 5 us.
IgtlClientTimings timingsOf(std::uint64_t client, int states, int first = 0) {
  IgtlClientTimings t{client, "127.0.0.1:4000" + std::to_string(client), {}};
  for (int i = first; i < first + states; ++i) t.states.push_back({{}, static_cast<std::uint64_t>(i), 100.0 + i, 10.0 * i, 5.0});
  return t;
}

}  // namespace

TEST(LatencySpread, IsTheNearestRankP50AndP99AndTheLargest) {
  std::vector<double> us(101);
  std::iota(us.begin(), us.end(), 0.0);  // 0 .. 100
  std::swap(us[3], us[90]);
  const LatencySpread s = spreadOf(us);
  EXPECT_DOUBLE_EQ(s.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(s.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(s.max_us, 100.0);
  const LatencySpread none = spreadOf({});
  EXPECT_DOUBLE_EQ(none.p99_us, 0.0);
  EXPECT_DOUBLE_EQ(none.max_us, 0.0);
}

TEST(IgtlClientLatency, SplitsEachStatesTimeIntoPipelineWaitAndSend) {
  const IgtlClientTimings t = timingsOf(3, 101);
  const IgtlClientLatency all = latencyOf(t);
  EXPECT_EQ(all.client, 3u);
  EXPECT_EQ(all.peer, "127.0.0.1:40003");
  EXPECT_EQ(all.states, 101u);
  EXPECT_DOUBLE_EQ(all.pipeline.p50_us, 150.0);
  EXPECT_DOUBLE_EQ(all.wait.p99_us, 990.0);
  EXPECT_DOUBLE_EQ(all.send.max_us, 5.0);
  EXPECT_DOUBLE_EQ(all.total.max_us, 200.0 + 1000.0 + 5.0);
  EXPECT_LE(all.pipeline.p99_us, all.total.p99_us);
  const IgtlClientLatency newer = latencyOf(t, 91);  // states 91 .. 100
  EXPECT_EQ(newer.states, 10u);
  EXPECT_DOUBLE_EQ(newer.pipeline.p50_us, 195.0);
  EXPECT_EQ(latencyOf(t, 500).states, 0u);
}

TEST(IgtlClientLatencies, GathersPiecesPerClientAndTellsOnlyWhatIsNewSinceTheLastCall) {
  IgtlClientLatencies l;
  l.add({timingsOf(1, 10), timingsOf(2, 4)});
  const std::vector<IgtlClientLatency> first = l.sinceLastCall();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].states, 10u);
  EXPECT_EQ(first[1].states, 4u);
  l.add({timingsOf(1, 5, 10)});  // client 1's next five; client 2 got none
  const std::vector<IgtlClientLatency> second = l.sinceLastCall();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].client, 1u);
  EXPECT_EQ(second[0].states, 5u);
  EXPECT_DOUBLE_EQ(second[0].pipeline.max_us, 114.0);
  EXPECT_TRUE(l.sinceLastCall().empty());
  const std::vector<IgtlClientLatency> overall = l.overall();
  ASSERT_EQ(overall.size(), 2u);
  EXPECT_EQ(overall[0].states, 15u);
  EXPECT_DOUBLE_EQ(l.pipeline().max_us, 114.0);  // 19 states: client 1's 0 .. 14, client 2's 0 .. 3
  EXPECT_DOUBLE_EQ(l.total().max_us, 114.0 + 140.0 + 5.0);
}
