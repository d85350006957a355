// JSON nesting is bounded before anything recurses over it: a recording header nested 65,000
// deep (valid CRC) once overflowed the stack in `info` and `replay`.
#include <gtest/gtest.h>

#include <sstream>

#include "io/files/bounded_json.h"
#include "io/files/instrument_json.h"
#include "tests/error_text.h"

using namespace flexnav;
using flexnav::testing::errorOf;

namespace {
std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }
}  // namespace

TEST(BoundedJson, DeepNestingIsRefusedShallowIsRead) {
  EXPECT_NO_THROW(parseJson(nested(kMaxJsonDepth)));
  EXPECT_EQ(errorOf([] { parseJson(nested(kMaxJsonDepth + 1)); }), "JSON nested deeper than 64 levels");
  EXPECT_EQ(errorOf([] { parseJson(nested(65000)); }), "JSON nested deeper than 64 levels");
  std::istringstream in("{\"a\": [1, 2, {\"b\": 3}]}");
  EXPECT_EQ(parseJson(in)["a"][2]["b"], 3);
  nlohmann::json j;
  EXPECT_FALSE(tryParseJson(nested(1000), j));
  EXPECT_FALSE(tryParseJson("{not json", j));
  EXPECT_TRUE(tryParseJson("[1]", j));
}

TEST(BoundedJson, AFileNestedDeepSaysSoInOneLine) {
  const std::string error = errorOf([] { parseInstrumentJson("{\"sensors\": " + nested(500) + "}", "deep.json"); });
  EXPECT_NE(error.find("nested deeper than 64 levels"), std::string::npos) << error;
}
