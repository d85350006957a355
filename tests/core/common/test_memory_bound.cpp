#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "core/common/memory_bound.h"
#include "core/shape/shape_reconstructor.h"
#include "core/sim/chain_simulator.h"

using namespace flexnav;

namespace {

std::string refusal(const std::function<void()>& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

InstrumentConfig colonoscope(double length_mm = 1600.0, int sensors = 32) {
  return makeUniformChain("scope", length_mm, 12.0, sensors, std::min(40.0, (length_mm - 80.0) / sensors), 40.0);
}

}  // namespace

TEST(MemoryBound, FiguresInTheUnitThatKeepsThemUnderAThousand) {
  EXPECT_EQ(bytesText(512.0), "512 bytes");
  EXPECT_EQ(bytesText(640e6), "640 MB");
  EXPECT_EQ(bytesText(4e9), "4 GB");
  EXPECT_EQ(bytesText(38.4e9), "38.4 GB");
  EXPECT_EQ(bytesText(999.4e6), "999 MB");
  EXPECT_EQ(bytesText(999.6e6), "1 GB");
}

TEST(MemoryBound, OverTheLimitIsOneLineWithTheFigureAndTheLimit) {
  EXPECT_EQ(refusal([] { checkMemoryBound("this job", 12e9); }), "this job needs 12 GB, over the 4 GB limit");
  EXPECT_EQ(refusal([] { checkMemoryBound("this job", 2e6, 1e6); }), "this job needs 2 MB, over the 1 MB limit");
  EXPECT_EQ(refusal([] { checkMemoryBound("this job", std::nan("")); }), "this job needs unbounded memory, over the 4 GB limit");
  EXPECT_EQ(refusal([] { checkMemoryBound("this job", 4e9); }), "");
}

TEST(MemoryBound, ASimulationOfAnHourAt4kHzIsRefusedBeforeItStarts) {
  SimulationSettings settings;
  settings.rate_hz = 4000.0;
  const InstrumentConfig scope = colonoscope();
  // 14.4 M sample times x 32 sensors x (88 + 80 + 220) bytes, the 7201 truth centrelines' 1602 points
  const double expected = 14400001.0 * 32 * (sizeof(ImuSample) + sizeof(TruthPose) + 220.0) +
                          14400001.0 * sizeof(std::pair<double, Pose>) + 7201.0 * 1602 * (sizeof(CentrelinePoint) + 60.0);
  EXPECT_DOUBLE_EQ(simulationBytes(3600.0, scope, settings), expected);
  EXPECT_EQ(refusal([&] { checkSimulationBound(3600.0, scope, settings); }),
            "simulating 4000 Hz x 3600 s x 32 sensors (a 1600 mm truth centreline every 0.5 s) needs " +
                bytesText(expected) + ", over the 4 GB limit");
  settings.rate_hz = 100.0;  // the default run: 60 s at 100 Hz, some 80 MB
  EXPECT_LT(simulationBytes(60.0, scope, settings), 0.1e9);
  EXPECT_EQ(refusal([&] { checkSimulationBound(600.0, scope, settings); }), "");
}

TEST(MemoryBound, ManySensorsOrAHugeTruthCentrelineAreRefusedToo) {
  SimulationSettings settings;
  EXPECT_NE(refusal([&] { checkSimulationBound(10.0, colonoscope(1e6, 100000), settings); }).find("x 100000 sensors"),
            std::string::npos);
  EXPECT_NE(refusal([&] { checkSimulationBound(10.0, colonoscope(1e9), settings); }).find("a 1e+09 mm truth centreline"),
            std::string::npos);
}

TEST(MemoryBound, AShapeOfAnInstrumentAKilometreLongIsRefusedAtTheReconstructor) {
  const ShapeSettings settings;  // 10 mm steps
  EXPECT_LT(shapeBytes(colonoscope(), settings), 0.1e6);  // 162 points: some 20 kB
  const InstrumentConfig long_one = colonoscope(1e9);
  EXPECT_GT(shapeBytes(long_one, settings), 1e10);
  const std::string line = refusal([&] { ShapeReconstructor(long_one, ShapeMethod::kSmooth, settings); });
  EXPECT_EQ(line, "a shape of this instrument (1e+09 mm at 10 mm steps: 1e+08 points, 32 sensors) needs " +
                      bytesText(shapeBytes(long_one, settings)) + ", over the 4 MB limit");
  EXPECT_NO_THROW(ShapeReconstructor(colonoscope(), ShapeMethod::kSmooth, settings));
}
