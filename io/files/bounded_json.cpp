#include "io/files/bounded_json.h"

#include <iterator>
#include <stdexcept>

namespace flexnav {

namespace {

bool withinDepth(int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
  if (depth >= kMaxJsonDepth)  // depth counts from 0 at the outermost value
    throw std::runtime_error("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  return true;
}

}  // namespace

nlohmann::json parseJson(const std::string& text) { return nlohmann::json::parse(text, withinDepth); }

nlohmann::json parseJson(std::istream& in) {
  return parseJson(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
}

bool tryParseJson(const std::string& text, nlohmann::json& out) {
  try {
    out = parseJson(text);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace flexnav
