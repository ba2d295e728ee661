// The `flatten` command of sketchfold-cli (README, "Command line"; docs/report.md): a 3D model file
// (OBJ, PLY, OFF, STL) unfolded into the same outputs and report as `run`.
#pragma once

#include <string>

namespace sf::cli {

struct FlattenArgs {
  std::string model;
  std::string out_dir;
  bool optimize = false;
  bool suggest_seams = false;  // the report's suggested_seams
  bool auto_seams = false;     // cut the model along them: its patterns are the pieces they give
  bool quiet = false;
};

// Exit status: 0 success, 2 input rejected (an unreadable file, a refused panel), 1 internal
// failure. report.json is always written.
int flattenCommand(const FlattenArgs& args);

}  // namespace sf::cli
