#include "io/mesh_file_reader.h"

#include <istream>

namespace sf::io::detail {

std::optional<MeshSoup> readObj(std::istream& in, Reader& r) {
  MeshSoup soup;
  std::map<std::string, int> panels;
  int group = -1;  // faces before any g/o line belong to no group
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") {
      if (!readPoint(words, soup, r, n)) return std::nullopt;
    } else if (key == "f") {
      std::vector<int> face;
      for (std::string t; words >> t;) {
        long i = 0;
        if (!wholeNumber(t.substr(0, t.find('/')), i) || i == 0) return r.fail(shown(t) + " is not a vertex index", n);
        const long count = static_cast<long>(soup.vertices.size());
        const long index = i > 0 ? i - 1 : count + i;  // negative: relative to the vertices so far
        if (index < 0 || index >= count)
          return r.fail("face refers to vertex " + std::to_string(i) + ", but only " + std::to_string(count) + " are defined before it", n);
        face.push_back(static_cast<int>(index));
      }
      if (group < 0) group = panelIndex(soup, panels, "(no group)");
      soup.faces.push_back(std::move(face));
      soup.face_panel.push_back(group);
    } else if (key == "g" || key == "o") {
      std::string name;
      std::getline(words >> std::ws, name);
      while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
      group = panelIndex(soup, panels, name.empty() ? "(no group)" : cleanName(name));
    }
  }
  // A file without groups is one panel.
  if (soup.panel_names.size() == 1 && soup.panel_names[0] == "(no group)") soup.panel_names[0] = "panel 0";
  return soup;
}

}  // namespace sf::io::detail
