// Private to the project file's reader (project_file_read.cpp; defined in project_json.cpp): a
// JSON object's fields read with every problem reported at its path, and numbers too large for a
// double caught. Which fields there are is the reader's.
#pragma once

#include "io/project_file.h"

#include <cmath>
#include <set>
#include <string>
#include <utility>

namespace sf::io::detail {

// JSON has no infinity; a number too large for a double (1e999) is how one gets in. The parser
// refuses such numbers without saying where they are, so parseMarkingOverflows replaces each by
// a marker string, and the reader reports it as non-finite where it meets it (isOverflowMarker).
Json parseMarkingOverflows(std::string text);
bool isOverflowMarker(const Json& j);

// The kind of a JSON value, for a message: "an object", "a list", "text", ...
std::string typeName(const Json& j);

// Reads one JSON object's known fields, records unknown ones, reports problems with their path.
class ObjectReader {
 public:
  ObjectReader(const Json& obj, std::string path, Diagnostics& diag, std::string stroke = {})
      : obj_(obj), path_(std::move(path)), diag_(diag), stroke_(std::move(stroke)) {}

  const Json* get(const char* key) {
    known_.insert(key);
    auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }
  std::string at(const char* key) const { return path_ + "/" + key; }

  void missing(const char* key, const std::string& what) {
    diag_.error(Code::MissingField, what + " is missing the required field \"" + key + "\".", stroke_, at(key));
  }
  void wrongType(const char* key, const std::string& expected, const Json& got) {
    diag_.error(Code::WrongType,
                "\"" + std::string(key) + "\" at " + at(key) + " must be " + expected + ", not " + typeName(got) + ".",
                stroke_, at(key));
  }
  void badValue(const char* key, const std::string& message) { diag_.error(Code::BadValue, message, stroke_, at(key)); }

  // An optional number; `valid` checks its range and names the rule in `rule` when it fails.
  template <class Valid>
  void number(const char* key, double& out, Valid valid, const char* rule) {
    const Json* j = get(key);
    if (!j) return;
    if (!j->is_number() && !isOverflowMarker(*j)) return wrongType(key, "a number", *j);
    const double x = j->is_number() ? j->get<double>() : HUGE_VAL;
    if (!std::isfinite(x) || !valid(x))
      return badValue(key, "\"" + std::string(key) + "\" at " + at(key) + " is " + j->dump() + "; it must be " + rule + ".");
    out = x;
  }

  // Unknown keys go to `sink`, each with a warning.
  void keepUnknown(Json& sink) {
    for (auto it = obj_.begin(); it != obj_.end(); ++it) {
      if (known_.count(it.key())) continue;
      sink[it.key()] = it.value();
      diag_.warning(Code::UnknownField,
                    "Unknown field \"" + it.key() + "\" at " + path_ + " is kept as it is but not used.", stroke_,
                    path_ + "/" + it.key());
    }
  }

 private:
  const Json& obj_;
  std::string path_;
  Diagnostics& diag_;
  std::string stroke_;
  std::set<std::string> known_;
};

}  // namespace sf::io::detail
