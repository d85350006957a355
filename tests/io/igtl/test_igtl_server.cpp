// The OpenIGTLink server against a client made with the OpenIGTLink library: TRANSFORM, POLYDATA,
// TDATA on request, STATUS and each shape's quality arrive and match the state to float precision; 20 clients come
// and go while states stream; a client that stops reading costs the server at most two states;
// bad addresses, a port in use and long names are refused. Hostile clients (plain sockets): a
// forged request size drops that client alone, with one log line, while the others keep getting
// states and the server still stops promptly; 17 idle clients: one refused, the 16 timed out,
// then a real client is served; a request with a bad CRC is counted and not acted on.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "core/shape/centreline_poses.h"
#include "io/igtl/igtl_server.h"
#include "io/igtl/igtl_shape_state.h"
#include "tests/error_text.h"
#include "tests/io/igtl/igtl_raw_peer.h"
#include "tests/io/igtl/igtl_test_client.h"
#include "tests/io/igtl/wait_for.h"

using namespace flexnav;
using flexnav::testing::errorOf;
using flexnav::testing::IgtlMessage;
using flexnav::testing::IgtlTestClient;
using flexnav::testing::waitFor;

namespace {

constexpr int kSensors = 32;
constexpr double kSpacing_mm = 50.0;

std::vector<double> sensorArcs() {
  std::vector<double> arcs;
  for (int i = 0; i < kSensors; ++i) arcs.push_back(kSpacing_mm * (i + 1));
  return arcs;
}

// A circular arc of radius 400 mm in the xy plane, turned by `phase` rad: samples every 5 mm with
// their frames (tangent, normal, binormal), sensors at sensorArcs().
InstrumentShape arcShape(double phase) {
  InstrumentShape shape;
  const double radius = 400.0;
  for (double s = 0.0; s <= kSpacing_mm * kSensors + 1e-9; s += 5.0) {
    const double a = s / radius + phase;
    CentrelineSample sample;
    sample.arc_mm = s;
    sample.position_mm = {radius * std::sin(a), radius * (1.0 - std::cos(a)), 10.0};
    sample.frame.col(0) = Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    sample.frame.col(1) = Eigen::Vector3d(-std::sin(a), std::cos(a), 0.0);
    sample.frame.col(2) = Eigen::Vector3d::UnitZ();
    shape.centreline.push_back(sample);
  }
  for (double arc : sensorArcs()) {
    const double a = arc / radius + phase;
    shape.sensor_positions_mm.emplace_back(radius * std::sin(a), radius * (1.0 - std::cos(a)), 10.0);
  }
  return shape;
}

constexpr std::uint64_t kUnix_us = 1765900000123456ULL;

std::shared_ptr<const IgtlState> stateAt(double phase, std::uint64_t unix_us = kUnix_us, const ShapeQuality& quality = {}) {
  return std::make_shared<const IgtlState>(
      igtlStateOfShape(arcShape(phase), quality, sensorArcs(), unix_us, std::chrono::steady_clock::now()));
}

IgtlServerSettings anyPort(double max_rate_hz = 0.0) {
  IgtlServerSettings settings;
  settings.port = 0;
  settings.max_rate_hz = max_rate_hz;
  return settings;
}

Eigen::Matrix4d matrixOf(igtl::TransformMessage::Pointer& message) {
  igtl::Matrix4x4 m;
  message->GetMatrix(m);
  Eigen::Matrix4d out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out(r, c) = m[r][c];
  return out;
}

}  // namespace

TEST(IgtlServer, SendsEverySensorTheBaseAndTheCentrelineToFloatPrecision) {
  IgtlServer server(anyPort());
  server.publish(stateAt(0.3));
  IgtlTestClient client(server.port());
  const InstrumentShape shape = arcShape(0.3);
  const std::vector<Eigen::Matrix4d> poses = sensorPoses(shape, sensorArcs());
  for (int i = 0; i < kSensors; ++i) {
    IgtlMessage m = client.next();
    ASSERT_EQ(m.type, "TRANSFORM");
    EXPECT_EQ(m.name, sensorTransformName(i));
    EXPECT_NEAR(m.time_s, kUnix_us * 1e-6, 1e-6);
    EXPECT_LT((matrixOf(m.transform) - poses[i]).cwiseAbs().maxCoeff(), 1e-4 * 400.0) << m.name;
  }
  IgtlMessage base = client.next();
  EXPECT_EQ(base.name, "BaseToTracker");
  EXPECT_LT((matrixOf(base.transform) - basePose(shape)).cwiseAbs().maxCoeff(), 1e-5);
  IgtlMessage line = client.next();
  ASSERT_EQ(line.type, "POLYDATA");
  EXPECT_EQ(line.name, "Centreline");
  igtl::PolyDataPointArray::Pointer points = line.polydata->GetPoints();
  ASSERT_EQ(points->GetNumberOfPoints(), static_cast<int>(shape.centreline.size()));
  float p[3];
  points->GetPoint(20, p);
  EXPECT_LT((Eigen::Vector3f(p[0], p[1], p[2]) - shape.centreline[20].position_mm.cast<float>()).norm(), 1e-3);
  ASSERT_EQ(line.polydata->GetLines()->GetNumberOfCells(), 1u);
  ASSERT_EQ(line.polydata->GetNumberOfAttributes(), 1);
  igtl::PolyDataAttribute* arc = line.polydata->GetAttribute(0);
  EXPECT_STREQ(arc->GetName(), "ArcLength");
  std::vector<float> arcs(arc->GetSize());
  arc->GetData(arcs.data());
  EXPECT_FLOAT_EQ(arcs.back(), static_cast<float>(shape.centreline.back().arc_mm));
}

TEST(IgtlServer, EachStateEndsWithItsShapesQualityAsStatus) {
  IgtlServer server(anyPort());
  IgtlTestClient client(server.port());
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_now == 1; }));
  server.publish(stateAt(0.1, kUnix_us, ShapeQuality{true, 3.14, 0}));
  IgtlMessage trusted = client.nextOf("STATUS");
  EXPECT_EQ(trusted.name, "ShapeQuality");
  EXPECT_EQ(trusted.status->GetCode(), 1);
  EXPECT_EQ(trusted.status->GetSubCode(), 0);
  EXPECT_STREQ(trusted.status->GetStatusString(), "tip sigma 3.1 mm");
  server.publish(stateAt(0.2, kUnix_us + 1, ShapeQuality{false, 80.0, kDoubtGyroClipped}));
  IgtlMessage doubted = client.nextOf("STATUS");
  EXPECT_EQ(doubted.name, "ShapeQuality");
  EXPECT_EQ(doubted.status->GetCode(), 2);  // STATUS_UNKNOWN_ERROR: sent, but wrong beyond its tolerance
  EXPECT_EQ(doubted.status->GetSubCode(), static_cast<igtlInt64>(kDoubtGyroClipped));
  EXPECT_STREQ(doubted.status->GetStatusString(), "NOT TRUSTED: tip sigma 80 mm: a gyroscope at its range's end");
  EXPECT_NEAR(doubted.time_s, (kUnix_us + 1) * 1e-6, 1e-6);
}

TEST(IgtlServer, SendsTrackingDataOnlyBetweenStartAndStopRequests) {
  IgtlServer server(anyPort());
  IgtlTestClient client(server.port());
  igtl::StartTrackingDataMessage::Pointer start = igtl::StartTrackingDataMessage::New();
  start->SetDeviceName("Client");
  client.send(start);
  ASSERT_TRUE(waitFor([&] { return server.counts().tdata_clients == 1; }));
  server.publish(stateAt(0.1));
  IgtlMessage m = client.nextOf("TDATA");
  EXPECT_EQ(m.name, "FlexNav");
  ASSERT_EQ(m.tdata->GetNumberOfTrackingDataElements(), kSensors);
  igtl::TrackingDataElement::Pointer element;
  m.tdata->GetTrackingDataElement(7, element);
  EXPECT_STREQ(element->GetName(), "Sensor07ToTracker");
  igtl::Matrix4x4 matrix;
  element->GetMatrix(matrix);
  const Eigen::Matrix4d truth = sensorPoses(arcShape(0.1), sensorArcs())[7];
  EXPECT_NEAR(matrix[0][3], truth(0, 3), 1e-3);
  EXPECT_NEAR(matrix[1][0], truth(1, 0), 1e-6);

  igtl::StopTrackingDataMessage::Pointer stop = igtl::StopTrackingDataMessage::New();
  stop->SetDeviceName("Client");
  client.send(stop);
  ASSERT_TRUE(waitFor([&] { return server.counts().tdata_clients == 0; }));
  server.publish(stateAt(0.2));
  for (int i = 0; i < kSensors + 2; ++i) EXPECT_NE(client.next().type, "TDATA");
}

TEST(IgtlServer, SendsTheHeldTransformsAndStatusToEachNewClient) {
  IgtlServer server(anyPort());
  IgtlBytes held;
  Eigen::Matrix4d model = Eigen::Matrix4d::Identity();
  model(0, 3) = 12.5;
  appendTransform(held, "ModelToTracker", model, kUnix_us);
  appendStatus(held, "FlexNav", IgtlStatusCode::kOk, "frames 10", kUnix_us);
  server.setHeld(held);
  for (int round = 0; round < 2; ++round) {
    IgtlTestClient client(server.port());
    IgtlMessage transform = client.next();
    EXPECT_EQ(transform.name, "ModelToTracker");
    EXPECT_NEAR(matrixOf(transform.transform)(0, 3), 12.5, 1e-6);
    IgtlMessage status = client.next();
    ASSERT_EQ(status.type, "STATUS");
    EXPECT_EQ(status.status->GetCode(), 1);
    EXPECT_STREQ(status.status->GetStatusString(), "frames 10");
  }
}

TEST(IgtlServer, KeepsServingWhileTwentyClientsComeAndGo) {
  IgtlServer server(anyPort());
  std::atomic<bool> stop{false};
  std::thread publisher([&] {
    for (int i = 0; !stop; ++i) {
      server.publish(stateAt(0.001 * i, kUnix_us + i));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  for (int i = 0; i < 20; ++i) {
    IgtlTestClient client(server.port());
    EXPECT_EQ(client.nextOf("POLYDATA").name, "Centreline") << "client " << i;
  }
  IgtlTestClient last(server.port());
  EXPECT_EQ(last.nextOf("TRANSFORM").name.substr(0, 6), "Sensor");
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_now == 1; }));
  stop = true;
  publisher.join();
  EXPECT_EQ(server.counts().clients_accepted, 21u);
}

TEST(IgtlServer, AClientThatStopsReadingCostsAtMostOneStateAndThenGetsTheNewest) {
  IgtlServer server(anyPort());
  IgtlTestClient client(server.port(), 5000);
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_now == 1; }));
  const std::shared_ptr<const IgtlState> older = stateAt(0.0, kUnix_us);
  const int states = 10000;  // ~70 MB in all: far more than the kernel's socket buffers hold
  for (int i = 1; i < states; ++i) server.publish(older);
  server.publish(stateAt(0.5, kUnix_us + 1));
  // Read what the kernel buffered: the stream goes on to the newest state, whole.
  int messages = 0;
  for (;; ++messages) {
    const IgtlMessage m = client.next();
    if (m.name == "Centreline" && std::llround(m.time_s * 1e6) == static_cast<long long>(kUnix_us + 1)) break;
    ASSERT_LT(messages, states * (kSensors + 3));
  }
  // Every state was sent or passed over; those sent are what the kernel's buffers took.
  const IgtlServerCounts counts = server.counts();
  EXPECT_EQ(counts.states_sent + counts.states_superseded, static_cast<std::uint64_t>(states));
  EXPECT_LT(counts.states_sent, static_cast<std::uint64_t>(states) / 2);
  EXPECT_LE(counts.pending_bytes_max, older->stream.size());
}

TEST(IgtlServer, SendsAtMostTheRateLimit) {
  IgtlServer server(anyPort(20.0));
  IgtlTestClient client(server.port());
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_now == 1; }));
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(500)) {
    server.publish(stateAt(0.0));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const IgtlServerCounts counts = server.counts();
  EXPECT_GE(counts.states_sent, 8u);
  EXPECT_LE(counts.states_sent, 12u);  // 20 Hz for 0.5 s
  EXPECT_GT(counts.states_superseded, 100u);
}

TEST(IgtlServer, TellsPerClientWhereEachStatesTimeWentThePipelineApartFromTheRateLimitsWait) {
  IgtlServer server(anyPort(10.0));  // a slot every 100 ms
  IgtlTestClient client(server.port());
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_now == 1; }));
  const auto frame_in = std::chrono::steady_clock::now() - std::chrono::milliseconds(3);  // the pipeline took 3 ms
  auto state = std::make_shared<IgtlState>(igtlStateOfShape(arcShape(0.1), {}, sensorArcs(), kUnix_us, frame_in));
  server.publish(state);  // sent at once: the client's first
  client.nextOf("STATUS");
  auto next = std::make_shared<IgtlState>(*state);
  next->unix_us = kUnix_us + 1;
  next->received = std::chrono::steady_clock::now();
  server.publish(next);  // waits for the next slot, ~100 ms after the first
  client.nextOf("STATUS");
  ASSERT_TRUE(waitFor([&] { return server.counts().states_sent == 2; }));
  const std::vector<IgtlClientTimings> taken = server.takeTimings();
  ASSERT_EQ(taken.size(), 1u);
  EXPECT_EQ(taken[0].client, 1u);
  EXPECT_EQ(taken[0].peer.rfind("127.0.0.1:", 0), 0u);
  ASSERT_EQ(taken[0].states.size(), 2u);
  const IgtlStateTiming& first = taken[0].states[0];
  const IgtlStateTiming& second = taken[0].states[1];
  EXPECT_EQ(first.unix_us, kUnix_us);
  EXPECT_EQ(second.unix_us, kUnix_us + 1);
  EXPECT_GE(first.pipeline_us, 3000.0);
  EXPECT_LT(first.wait_us, 50000.0);
  EXPECT_GT(second.wait_us, 50000.0);  // the limiter's, not the pipeline's
  EXPECT_LT(second.pipeline_us, 50000.0);
  EXPECT_GE(second.send_us, 0.0);
  EXPECT_DOUBLE_EQ(second.total_us(), second.pipeline_us + second.wait_us + second.send_us);
  EXPECT_TRUE(server.takeTimings()[0].states.empty());  // taken once
}

TEST(IgtlServer, RefusesBadAddressesAPortInUseAndLongNames) {
  IgtlServerSettings bad = anyPort();
  bad.bind_address = "localhost:x";
  EXPECT_EQ(errorOf<std::runtime_error>([&] { IgtlServer s(bad); }),
            "cannot listen on localhost:x:0: not an IPv4 address");
  IgtlServer first(anyPort());
  IgtlServerSettings same = anyPort();
  same.port = first.port();
  EXPECT_EQ(errorOf<std::runtime_error>([&] { IgtlServer s(same); }),
            "cannot listen on 127.0.0.1:" + std::to_string(first.port()) + ": Address already in use");
  EXPECT_EQ(errorOf<std::invalid_argument>([] { checkIgtlName("InstrumentToTrackerXYZ", "--set"); }),
            "--set 'InstrumentToTrackerXYZ': an OpenIGTLink name has 1 to 20 characters");
  EXPECT_NO_THROW(checkIgtlName("InstrumentToTracker", "--set"));
}

using flexnav::testing::forgedHeader;
using flexnav::testing::LogLines;
using flexnav::testing::RawClient;
using flexnav::testing::secondsToDestroy;

TEST(IgtlServer, AForgedRequestSizeDropsThatClientAloneWhileTheOthersKeepGettingStates) {
  LogLines log;
  IgtlServerSettings settings = anyPort();
  settings.log = log.sink();
  auto server = std::make_unique<IgtlServer>(settings);
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> published{0};
  std::thread publisher([&] {
    while (!stop) {
      server->publish(stateAt(0.0, kUnix_us + published++));
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  IgtlTestClient client(server->port());
  EXPECT_EQ(client.nextOf("POLYDATA").name, "Centreline");
  RawClient hostile(server->port());
  hostile.send(forgedHeader("GET_STATUS", "", 0xFFFFFFC6ULL));
  ASSERT_TRUE(waitFor([&] { return server->counts().drops.bad_body_size == 1; }));
  // The client gets states published after the drop.
  const std::uint64_t after_us = kUnix_us + published;
  while (std::llround(client.nextOf("POLYDATA").time_s * 1e6) < static_cast<long long>(after_us)) {
  }
  EXPECT_EQ(log.count("OpenIGTLink client " + hostile.address() +
                      ": dropped: a GET_STATUS body of 4294967238 bytes (header version 1 allows 0 to 0)"), 1);
  EXPECT_EQ(log.count(": accepted (1 of 16 clients)"), 1);
  EXPECT_EQ(log.count(": accepted (2 of 16 clients)"), 1);
  // A client stalled in the middle of a header is still connected: the server stops promptly.
  RawClient stalled(server->port());
  const std::vector<std::uint8_t> header = forgedHeader("GET_STATUS", "", 0);
  stalled.send(std::vector<std::uint8_t>(header.begin(), header.begin() + 30));
  ASSERT_TRUE(waitFor([&] { return server->counts().clients_now == 2; }));
  const IgtlServerCounts counts = server->counts();
  EXPECT_EQ(counts.clients_accepted, 3u);
  EXPECT_EQ(counts.drops.bad_header + counts.drops.bad_body + counts.drops.crc_errors, 0u);
  stop = true;
  publisher.join();
  EXPECT_LT(secondsToDestroy(server), 1.0);  // 0.1 s on an idle machine
}

TEST(IgtlServer, IdleClientsAreTimedOutAndARealClientIsThenServed) {
  LogLines log;
  IgtlServerSettings settings = anyPort();
  settings.idle_timeout_s = 0.5;
  settings.log = log.sink();
  IgtlServer server(settings);
  server.publish(stateAt(0.2));  // each idle client takes one state into its socket's buffers, then nothing
  std::vector<std::unique_ptr<RawClient>> idle;
  for (std::uint64_t i = 1; i <= 17; ++i) {  // one by one: the listen queue holds 8
    idle.push_back(std::make_unique<RawClient>(server.port()));
    ASSERT_TRUE(waitFor([&] { return server.counts().clients_accepted + server.counts().clients_refused == i; }));
  }
  ASSERT_TRUE(waitFor([&] { return server.counts().clients_timed_out == 16 && server.counts().clients_now == 0; }))
      << server.counts().clients_timed_out << " timed out, " << server.counts().clients_now << " now";
  IgtlServerCounts counts = server.counts();
  EXPECT_EQ(counts.clients_accepted, 16u);
  EXPECT_EQ(counts.clients_refused, 1u);
  EXPECT_EQ(log.count(": refused (16 clients already)"), 1);
  EXPECT_EQ(log.count(": dropped: idle for 0.5 s (nothing read from it or sent to it)"), 16);
  EXPECT_EQ(log.count("OpenIGTLink client " + idle[0]->address() + ": accepted (1 of 16 clients)"), 1);
  IgtlTestClient client(server.port());
  EXPECT_EQ(client.nextOf("POLYDATA").name, "Centreline");
  EXPECT_EQ(server.counts().clients_accepted, 17u);
}

TEST(IgtlServer, ARequestWithABadCrcIsCountedAndNotActedOn) {
  IgtlServerSettings settings = anyPort();
  LogLines log;
  settings.log = log.sink();
  IgtlServer server(settings);
  IgtlTestClient client(server.port());
  igtl::StartTrackingDataMessage::Pointer start = igtl::StartTrackingDataMessage::New();
  start->SetDeviceName("Client");
  start->Pack();
  const auto* packed = static_cast<const std::uint8_t*>(start->GetPackPointer());
  std::vector<std::uint8_t> corrupt(packed, packed + start->GetPackSize());
  corrupt.back() ^= 0x01;
  client.sendBytes(corrupt);
  ASSERT_TRUE(waitFor([&] { return server.counts().drops.crc_errors == 1; }));
  EXPECT_EQ(server.counts().tdata_clients, 0u);
  client.send(start);
  ASSERT_TRUE(waitFor([&] { return server.counts().tdata_clients == 1; }));
  EXPECT_EQ(server.counts().clients_now, 1u);
  EXPECT_EQ(log.count("dropped"), 0);
}
