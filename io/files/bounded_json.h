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

/// What went wrong, in FlexNav's words: nlohmann's "[json.exception.type_error.302] type must be
/// number, but is string" becomes "expected a number, found a string", "key 'x' not found"
/// "field 'x' is missing"; other exceptions' text as it is.
std::string jsonReason(const std::exception& e);

/// The same, for text that may not be JSON at all: false (and `out` untouched) where it is not.
bool tryParseJson(const std::string& text, nlohmann::json& out);

}  // namespace flexnav
