// JSON nesting is bounded before anything recurses over it: a recording header nested 65,000
// deep (valid CRC) once overflowed the stack in `info` and `replay`.
#include <gtest/gtest.h>

#include <sstream>

#include "io/files/bounded_json.h"
#include "io/files/instrument_json.h"
#include "io/files/text_format.h"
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

TEST(BoundedJson, LibraryErrorsInFlexNavsWords) {
  const auto reason = [](auto&& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return jsonReason(e);
    }
    return std::string();
  };
  const nlohmann::json j = parseJson("{\"a\": \"text\", \"n\": 3}");
  EXPECT_EQ(reason([&] { (void)j.at("a").get<double>(); }), "expected a number, found a string");
  EXPECT_EQ(reason([&] { (void)j.at("n").at("x"); }), "expected an object or array, found a number");
  EXPECT_EQ(reason([&] { (void)j.at("length_mm"); }), "field 'length_mm' is missing");
  EXPECT_EQ(reason([] { parseJson("{\"a\": }"); }).rfind("not valid JSON (", 0), 0u);
  // Through a reader: one line, the file and the field's trouble, no "[json.exception...]".
  const std::string error =
      errorOf([] { parseInstrumentJson("{\"name\":\"x\",\"length_mm\":\"long\",\"diameter_mm\":5,\"sensors\":[]}", "i.json"); });
  EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;
  EXPECT_NE(error.find("i.json: expected a number, found a string"), std::string::npos) << error;
}

TEST(BoundedJson, AParseErrorDoesNotEchoTheFilesBytes) {
  // Found by fuzzing: nlohmann quotes the token it stopped at, raw, so a file's line break or
  // carriage return ended up inside the one-line error.
  const std::string reason = errorOf([] { parseInstrumentJson("{\n  \"name\r\n: 1}", "i.json"); });
  EXPECT_NE(reason.find("i.json: not valid JSON (parse error at line 2"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("last read"), std::string::npos) << reason;
  EXPECT_EQ(reason.find_first_of("\r\n"), std::string::npos) << reason;
}

TEST(TextFormat, QuotedInputIsOnePrintableLine) {
  EXPECT_EQ(quotable("1e400"), "1e400");
  EXPECT_EQ(quotable("a\nb\rc\x01"), "a\\x0ab\\x0dc\\x01");
  EXPECT_EQ(quotable(std::string(100, 'x'), 5), "xxxxx...");
}
