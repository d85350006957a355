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

namespace {

std::string withArticle(const std::string& type) {
  return (type.find_first_of("aeiou") == 0 ? "an " : "a ") + type;
}

// "type must be number, but is string" -> "expected a number, found a string"
std::string typeReason(const std::string& text) {
  const std::string must = "type must be ", but = ", but is ";
  const std::size_t b = text.find(but);
  if (text.rfind(must, 0) != 0 || b == std::string::npos) return text;
  return "expected " + withArticle(text.substr(must.size(), b - must.size())) + ", found " + withArticle(text.substr(b + but.size()));
}

// nlohmann quotes the token it stopped at ("; last read: '...'"), raw: any bytes of the file,
// line breaks included. The line and column say where; the token is left out.
std::string withoutLastRead(const std::string& text) {
  const std::size_t start = text.find("; last read: '");
  if (start == std::string::npos) return text;
  const std::size_t expected = text.rfind("'; expected ");
  return text.substr(0, start) + (expected != std::string::npos && expected >= start ? "; " + text.substr(expected + 3) : "");
}

}  // namespace

std::string jsonReason(const std::exception& e) {
  const auto* json_error = dynamic_cast<const nlohmann::json::exception*>(&e);
  if (!json_error) return e.what();
  std::string text = e.what();
  const std::size_t tag_end = text.find("] ");
  if (tag_end != std::string::npos) text = text.substr(tag_end + 2);
  if (dynamic_cast<const nlohmann::json::parse_error*>(&e)) return "not valid JSON (" + withoutLastRead(text) + ")";
  if (text.rfind("type must be ", 0) == 0) return typeReason(text);
  const std::string use = "cannot use at() with ";
  if (text.rfind(use, 0) == 0) return "expected an object or array, found " + withArticle(text.substr(use.size()));
  const std::size_t key = text.find("key '");
  if (key != std::string::npos && text.find("' not found") != std::string::npos)
    return "field " + text.substr(key + 4, text.find("' not found") - key - 3) + " is missing";
  return text;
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
