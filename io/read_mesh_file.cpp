#include "io/read_mesh_file.h"

#include "io/mesh_file_reader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace sf::io {

using namespace detail;

std::optional<MeshSoup> readMeshFile(const std::string& path, Diagnostics& diag) {
  Reader r(path, diag);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".obj" && ext != ".ply" && ext != ".off" && ext != ".stl") return r.fail("unknown model format " + shown(ext) + " (OBJ, PLY, OFF or STL)");
  std::ifstream in(path, std::ios::binary);
  if (!in) return r.fail("cannot open the file");
  std::optional<MeshSoup> soup;
  if (ext == ".obj") {
    soup = readObj(in, r);
  } else if (ext == ".ply") {
    soup = readPly(in, path, r);
  } else if (ext == ".off") {
    soup = readAsciiOff(in, r);
  } else {
    soup = readStl(path, r);
  }
  if (soup && soup->faces.empty()) return r.fail("the file has no faces (is it empty, truncated or broken?)");
  return soup;
}

}  // namespace sf::io
