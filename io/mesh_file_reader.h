// Shared by the model-file readers (private to io/): the reader that reports a file's first
// problem, token helpers, and one reader per format (read_obj.cpp, read_ply.cpp, read_off.cpp,
// read_stl.cpp), which read_mesh_file.cpp picks by extension. World mm, as the file's units.
#pragma once

#include "diagnostics/diagnostic.h"
#include "import/mesh_soup.h"

#include <filesystem>
#include <iosfwd>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace sf::io::detail {

// Reports the first problem of a file, naming it and the line.
class Reader {
 public:
  Reader(const std::string& path, Diagnostics& diag) : name_(std::filesystem::path(path).filename().string()), diag_(diag) {}
  // `line` 0: the file as a whole.
  std::nullopt_t fail(const std::string& what, int line = 0) {
    diag_.error(Code::ModelUnreadable, where(line) + what);
    return std::nullopt;
  }
  std::nullopt_t nonFinite(int line = 0) {
    diag_.error(Code::NonFiniteCoordinate, where(line) + "a vertex coordinate is not a finite number");
    return std::nullopt;
  }

 private:
  std::string where(int line) const { return name_ + (line > 0 ? ", line " + std::to_string(line) : std::string()) + ": "; }
  std::string name_;
  Diagnostics& diag_;
};

// A token of the file for a message: printable ASCII only, at most 24 characters.
std::string shown(const std::string& token);
// A group name as the patterns, seams and report will show it: valid UTF-8 is kept, any other
// byte (and control characters) becomes '?'.
std::string cleanName(const std::string& name);
// Parses a whole token as a number (strtod accepts "nan" and "inf": the caller checks).
bool number(const std::string& token, double& out);
bool wholeNumber(const std::string& token, long& out);
// Three numbers from `words` as the next vertex; false after reporting what is wrong.
bool readPoint(std::istringstream& words, MeshSoup& soup, Reader& r, int line);
// Panel index of a name, adding it on first sight.
int panelIndex(MeshSoup& soup, std::map<std::string, int>& index, const std::string& name);

// The formats; each returns nullopt after reporting what is wrong.
std::optional<MeshSoup> readObj(std::istream& in, Reader& r);
std::optional<MeshSoup> readPly(std::istream& in, const std::string& path, Reader& r);
std::optional<MeshSoup> readAsciiOff(std::istream& in, Reader& r);
std::optional<MeshSoup> readStl(const std::string& path, Reader& r);

}  // namespace sf::io::detail
