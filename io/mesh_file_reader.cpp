#include "io/mesh_file_reader.h"

#include <cstdlib>

namespace sf::io::detail {

// A token of the file for a message: printable ASCII only, at most 24 characters.
std::string shown(const std::string& token) {
  std::string out = "'";
  for (char c : token.substr(0, 24)) out += (c >= 32 && c < 127) ? c : '?';
  return out + (token.size() > 24 ? "...'" : "'");
}

// A group name as the patterns, seams and report will show it: valid UTF-8 is kept, any other
// byte (and control characters) becomes '?'.
std::string cleanName(const std::string& name) {
  std::string out;
  for (size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    const size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool ok = len > 0 && i + len <= name.size() && !(len == 1 && c < 32);
    for (size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(name[i + k]) >> 6) == 0x2;
    out += ok ? name.substr(i, len) : "?";
    i += ok ? len : 1;
  }
  return out;
}

// Parses a whole token as a number (strtod accepts "nan" and "inf": the caller checks).
bool number(const std::string& token, double& out) {
  char* end = nullptr;
  out = std::strtod(token.c_str(), &end);
  return !token.empty() && *end == '\0';
}

bool wholeNumber(const std::string& token, long& out) {
  char* end = nullptr;
  out = std::strtol(token.c_str(), &end, 10);
  return !token.empty() && *end == '\0';
}

// Three numbers from `words` as the next vertex; false after reporting what is wrong.
bool readPoint(std::istringstream& words, MeshSoup& soup, Reader& r, int line) {
  std::string t[3];
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k)
    if (!(words >> t[k]) || !number(t[k], p[k])) return r.fail("a vertex needs three numbers", line), false;
  if (!p.allFinite()) return r.nonFinite(line), false;
  soup.vertices.push_back(p);
  return true;
}

// Panel index of a name, adding it on first sight.
int panelIndex(MeshSoup& soup, std::map<std::string, int>& index, const std::string& name) {
  auto [it, fresh] = index.emplace(name, static_cast<int>(soup.panel_names.size()));
  if (fresh) soup.panel_names.push_back(name);
  return it->second;
}

}  // namespace sf::io::detail
