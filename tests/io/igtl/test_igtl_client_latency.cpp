// Where each client's states spent their time: the spread (p50, p99, max) of known samples; one
// client's parts and total; timings taken from a server in pieces gathered per client, each
// progress line's figures over the new states only, the pipeline and total over every client's.
#include <gtest/gtest.h>

#include <numeric>

#include "io/igtl/igtl_client_latency.h"

using namespace flexnav;

namespace {

// States first .. first + states - 1; state i: pipeline 100 + i, wait 10 * i, send 5 us.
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

TEST(IgtlClientLatencies, SplitEachClientsTimeIntoPipelineWaitAndSend) {
  IgtlClientLatencies l;
  l.add({timingsOf(3, 101)});
  const std::vector<IgtlClientLatency> all = l.overall();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].client, 3u);
  EXPECT_EQ(all[0].peer, "127.0.0.1:40003");
  EXPECT_EQ(all[0].states, 101u);
  EXPECT_DOUBLE_EQ(all[0].pipeline.p50_us, 150.0);
  EXPECT_DOUBLE_EQ(all[0].wait.p99_us, 990.0);
  EXPECT_DOUBLE_EQ(all[0].send.max_us, 5.0);
  EXPECT_DOUBLE_EQ(all[0].total.max_us, 200.0 + 1000.0 + 5.0);
  EXPECT_DOUBLE_EQ(all[0].total.p50_us, 150.0 + 500.0 + 5.0);
  EXPECT_LE(all[0].pipeline.p99_us, all[0].total.p99_us);
}

TEST(IgtlClientLatencies, GatherPiecesPerClientAndTellOnlyWhatIsNewSinceTheLastCall) {
  IgtlClientLatencies l;
  l.add({timingsOf(1, 10), timingsOf(2, 4)});
  const std::vector<IgtlClientLatency> first = l.sinceLastCall();
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].states, 10u);
  EXPECT_EQ(first[1].states, 4u);
  l.add({timingsOf(1, 5, 10), timingsOf(2, 0)});  // client 1's next five; client 2 got none
  const std::vector<IgtlClientLatency> second = l.sinceLastCall();
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].client, 1u);
  EXPECT_EQ(second[0].states, 5u);
  EXPECT_DOUBLE_EQ(second[0].pipeline.p50_us, 112.0);  // states 10 .. 14
  EXPECT_DOUBLE_EQ(second[0].pipeline.max_us, 114.0);
  EXPECT_TRUE(l.sinceLastCall().empty());
  const std::vector<IgtlClientLatency> overall = l.overall();
  ASSERT_EQ(overall.size(), 2u);
  EXPECT_EQ(overall[0].states, 15u);
  EXPECT_EQ(overall[1].states, 4u);
  EXPECT_DOUBLE_EQ(l.pipeline().max_us, 114.0);  // 19 states: client 1's 0 .. 14, client 2's 0 .. 3
  EXPECT_DOUBLE_EQ(l.pipeline().p50_us, 105.0);  // 100 .. 114 and 100 .. 103: the 10th smallest of 19
  EXPECT_DOUBLE_EQ(l.total().max_us, 114.0 + 140.0 + 5.0);
}
