#include <gtest/gtest.h>

#include "io/files/instrument_json.h"

using namespace flexnav;

namespace {
const std::string kDemo = std::string(FLEXNAV_SOURCE_DIR) + "/resources/instruments/demo_colonoscope.json";

std::string errorOf(const std::string& json) {
  try {
    parseInstrumentJson(json, "i.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(InstrumentJson, TheDemoColonoscope) {
  const InstrumentConfig c = readInstrumentJson(kDemo);
  EXPECT_DOUBLE_EQ(c.length_mm, 1600.0);
  EXPECT_DOUBLE_EQ(c.diameter_mm, 13.0);
  ASSERT_EQ(c.sensors.size(), 32u);
  for (size_t i = 1; i < c.sensors.size(); ++i) EXPECT_DOUBLE_EQ(c.sensors[i].arc_mm - c.sensors[i - 1].arc_mm, 50.0);
  // Round trip.
  const InstrumentConfig again = parseInstrumentJson(instrumentToJson(c), "again.json");
  EXPECT_EQ(again.sensors.size(), 32u);
  EXPECT_DOUBLE_EQ(again.sensors.back().arc_mm, c.sensors.back().arc_mm);
}

TEST(InstrumentJson, BadConfigsAreRefusedWithTheReason) {
  EXPECT_NE(errorOf("{").find("i.json: "), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5})").find("missing field 'sensors'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[]})").find("no sensors"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"id":0,"arc_mm":50},{"id":1,"arc_mm":20}]})")
                .find("strictly increasing"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"id":0,"arc_mm":150}]})")
                .find("outside the instrument"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"id":0,"arc_mm":50,"sensor_to_segment":[1,1,0,0]}]})")
                .find("unit quaternion"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"id":0,"arc_mm":50,"sensor_to_segment":[1,0,0]}]})")
                .find("[w, x, y, z]"), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":"long","diameter_mm":5,"sensors":[{"id":0,"arc_mm":50}]})")
                .find("i.json: "), std::string::npos);
  EXPECT_NE(errorOf(R"({"name":"x","length_mm":100,"diameter_mm":5,"sensors":[{"arc_mm":50}]})")
                .find("'id' and 'arc_mm'"), std::string::npos);
}
