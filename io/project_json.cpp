#include "io/project_json.h"

namespace sf::io::detail {

const char* const kOverflowMarker = "\x01sketchfold-number-overflow";

Json parseMarkingOverflows(std::string text) {
  for (int attempt = 0;; ++attempt) {
    try {
      return Json::parse(text);
    } catch (const Json::out_of_range& e) {
      const std::string what = e.what();
      const size_t a = what.find('\''), b = what.rfind('\'');
      const std::string token = a != std::string::npos && b > a ? what.substr(a + 1, b - a - 1) : std::string();
      const size_t at = token.empty() ? std::string::npos : text.find(token);
      if (attempt > 10000 || at == std::string::npos) throw;
      text.replace(at, token.size(), Json(kOverflowMarker).dump());
    }
  }
}

bool isOverflowMarker(const Json& j) { return j.is_string() && j.get<std::string>() == kOverflowMarker; }

std::string typeName(const Json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "a list";
  if (j.is_string()) return "text";
  if (j.is_boolean()) return "true/false";
  if (j.is_null()) return "null";
  return "a number";
}

}  // namespace sf::io::detail
