#include "io/mesh_file_reader.h"

#include <istream>

namespace sf::io::detail {

// ASCII OFF: "OFF" (or COFF, NOFF, ...), the counts, vertex lines (x y z first), face lines
// (n, then n indices; colours after them are ignored). Comments start with '#'.
std::optional<MeshSoup> readAsciiOff(std::istream& in, Reader& r) {
  std::string line;
  int n = 0;
  auto next = [&](std::istringstream& words) {
    while (std::getline(in, line)) {
      ++n;
      line = line.substr(0, line.find('#'));
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      words = std::istringstream(line);
      return true;
    }
    return false;
  };
  std::istringstream words;
  std::string key;
  if (!next(words) || !(words >> key) || key.size() < 3 || key.compare(key.size() - 3, 3, "OFF") != 0) return r.fail("not an OFF file (no 'OFF' first)", n);
  if (line.find("BINARY") != std::string::npos) return r.fail("binary OFF is not read; save the model as ASCII OFF, OBJ or PLY", n);
  long vertices = 0, faces = 0;
  std::string tv, tf;
  if (!(words >> tv >> tf) && (!next(words) || !(words >> tv >> tf))) return r.fail("the counts of vertices and faces are missing", n);
  if (!wholeNumber(tv, vertices) || !wholeNumber(tf, faces) || vertices < 0 || faces < 0) return r.fail("the counts of vertices and faces are not whole numbers", n);
  MeshSoup soup;
  for (long i = 0; i < vertices; ++i) {
    if (!next(words)) return r.fail("the file ends after " + std::to_string(i) + " of its " + std::to_string(vertices) + " vertices");
    if (!readPoint(words, soup, r, n)) return std::nullopt;
  }
  for (long i = 0; i < faces; ++i) {
    if (!next(words)) return r.fail("the file ends after " + std::to_string(i) + " of its " + std::to_string(faces) + " faces");
    std::string tc;
    long count = 0;
    if (!(words >> tc) || !wholeNumber(tc, count) || count < 0) return r.fail("a face starts with its corner count", n);
    std::vector<int> face;
    for (long k = 0; k < count; ++k) {
      std::string ti;
      long index = 0;
      if (!(words >> ti) || !wholeNumber(ti, index)) return r.fail("the face has fewer indices than its count", n);
      if (index < 0 || index >= vertices) return r.fail("face refers to vertex " + std::to_string(index) + " of " + std::to_string(vertices), n);
      face.push_back(static_cast<int>(index));
    }
    soup.faces.push_back(std::move(face));
    soup.face_panel.push_back(0);
  }
  soup.panel_names = {"panel 0"};
  return soup;
}

}  // namespace sf::io::detail
