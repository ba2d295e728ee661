// Reading and writing the sketchfold project file (docs/format.md, version 1).
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"

#include <nlohmann/json.hpp>

#include <map>
#include <optional>
#include <string>

namespace sf::io {

using Json = nlohmann::ordered_json;

// Fields sketchfold does not know, kept verbatim so that a load/save round trip preserves them
// (forward compatibility). Each member holds the unknown keys of one JSON object.
struct UnknownFields {
  Json root = Json::object();
  Json material = Json::object();
  Json settings = Json::object();
  Json views = Json::object();                // unknown view names and their content
  std::array<Json, 3> view{Json::object(), Json::object(), Json::object()};
  std::array<Json, 3> background{Json::object(), Json::object(), Json::object()};
  std::map<std::string, Json> stroke;        // by stroke id
  std::map<std::string, Json> fold;          // by stroke id, unknown keys of "fold"
  std::map<std::string, Json> piece;         // by piece name
};

struct Project {
  Sketch sketch;
  UnknownFields unknown;
};

struct LoadResult {
  std::optional<Project> project;  // set only when the file has no error
  Diagnostics diag;
};

// What a loader does with a sketch whose geometry validateSketch rejects: the CLI rejects it;
// the application opens it (a sketch in progress) and lists the problems as warnings.
enum class SketchCheck { Reject, Warn };

// Parses and validates (format, then sketch geometry via validateSketch). Never throws.
LoadResult parseProject(const std::string& text, SketchCheck check = SketchCheck::Reject);
LoadResult readProject(const std::string& path, SketchCheck check = SketchCheck::Reject);

// Warns (missing-background) about background images that do not exist next to `project_path`.
void checkBackgroundImages(const Project& project, const std::string& project_path, Diagnostics& diag);

// The project as JSON text, known fields in docs/format.md's order, unknown ones after them.
std::string serializeProject(const Project& project);
// Writes atomically: a temporary file in the same folder, then a rename. False, with a
// Code::Io error naming the file, on failure (diagnostics/diagnostic.h).
bool writeProject(const Project& project, const std::string& path, Diagnostics& diag);

}  // namespace sf::io
