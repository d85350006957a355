#pragma once
// JSON parsed with its nesting bounded: a recording header nested 65,000 deep once overflowed the
// stack (nlohmann's dump and destructor recurse). No FlexNav file nests deeper than a few levels.
#include <istream>
#include <string>

#include <nlohmann/json.hpp>

namespace flexnav {

constexpr int kMaxJsonDepth = 64;

/// Throws nlohmann::json::exception for malformed text, std::runtime_error "nested deeper than
/// 64 levels" for deep nesting.
nlohmann::json parseJson(const std::string& text);
nlohmann::json parseJson(std::istream& in);

/// The same, for text that may not be JSON at all: false (and `out` untouched) where it is not.
bool tryParseJson(const std::string& text, nlohmann::json& out);

}  // namespace flexnav
