#include "io/read_mesh_file.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace sf::io {
namespace {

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

// ASCII PLY: a vertex element with x, y, z and a face element with a vertex index list and an
// optional integer property `panel`; other elements and properties are skipped.
struct PlyElement {
  std::string name;
  long count = 0;
  std::vector<std::string> properties;  // names; a list property is called by its name too
  std::vector<std::string> types;       // per property (a list's: its count type)
  int list = -1;                        // which property is the face's index list
  std::string list_item_type;           // the type of that list's items
  long min_bytes = 0;                   // an element's smallest size in a binary file
};

// Bytes of a PLY scalar type (0 when unknown).
int plyTypeSize(const std::string& type) {
  for (const auto& [names, size] : std::vector<std::pair<std::vector<std::string>, int>>{
           {{"char", "uchar", "int8", "uint8"}, 1}, {{"short", "ushort", "int16", "uint16"}, 2},
           {{"int", "uint", "float", "int32", "uint32", "float32"}, 4}, {{"double", "float64"}, 8}})
    if (std::find(names.begin(), names.end(), type) != names.end()) return size;
  return 0;
}

// The header after its first two lines ("ply", "format ..."); `n` counts the lines read.
std::optional<std::vector<PlyElement>> readPlyHeader(std::istream& in, Reader& r, int& n) {
  std::vector<PlyElement> elements;
  std::string line;
  while (std::getline(in, line)) {
    ++n;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "element") {
      PlyElement e;
      std::string count;
      if (!(words >> e.name >> count) || !wholeNumber(count, e.count) || e.count < 0) return r.fail("bad element line", n);
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) return r.fail("a property before any element", n);
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type;
        if (plyTypeSize(item_type) == 0) return r.fail("unknown property type " + shown(item_type), n);
        elements.back().list = static_cast<int>(elements.back().properties.size());
        elements.back().list_item_type = item_type;
        type = count_type;
      }
      if (plyTypeSize(type) == 0) return r.fail("unknown property type " + shown(type), n);
      elements.back().types.push_back(type);
      elements.back().min_bytes += plyTypeSize(type);
      words >> name;
      elements.back().properties.push_back(name);
    } else if (key == "end_header") {
      return elements;
    }
  }
  return r.fail("the PLY header has no end_header");
}

// One element's values, from an ASCII line or binary bytes: its scalars (as doubles) and its
// index list. `fail` names what is wrong.
class PlyRecords {
 public:
  enum class Format { Ascii, LittleEndian, BigEndian };
  PlyRecords(std::istream& in, Format format, int line) : in_(in), format_(format), line_(line) {}
  int line() const { return format_ == Format::Ascii ? line_ : 0; }  // binary data has no lines

  // false with `fail` set at the end of the file or on a bad value.
  bool read(const PlyElement& e, std::vector<double>& scalar, std::vector<int>& list, std::string& fail) {
    scalar.assign(e.properties.size(), 0.0);
    list.clear();
    if (format_ == Format::Ascii) {
      std::string text;
      if (!std::getline(in_, text)) return fail = "", false;
      ++line_;
      std::istringstream words(text);
      tokens_.clear();
      for (std::string t; words >> t;) tokens_.push_back(t);
      at_ = 0;
    } else if (in_.peek() == std::char_traits<char>::eof()) {
      return fail = "", false;
    }
    for (size_t k = 0; k < e.properties.size(); ++k) {
      if (static_cast<int>(k) == e.list) {
        double count = 0;
        if (!value(e.types[k], count) || count < 0 || count != std::floor(count)) return fail = "bad index list", false;
        for (long j = 0; j < static_cast<long>(count); ++j) {
          double index = 0;
          if (!value(e.list_item_type, index) || index != std::floor(index)) return fail = "the index list is short", false;
          list.push_back(static_cast<int>(std::clamp(index, -1.0, 2e9)));
        }
      } else if (!value(e.types[k], scalar[k])) {
        return fail = shown(e.properties[k]) + " is missing or not a number", false;
      }
    }
    return true;
  }

 private:
  bool value(const std::string& type, double& out) {
    if (format_ == Format::Ascii) return at_ < tokens_.size() && number(tokens_[at_++], out);
    const int size = plyTypeSize(type);
    unsigned char b[8] = {};
    if (!in_.read(reinterpret_cast<char*>(b), size)) return false;
    if (format_ == Format::BigEndian) std::reverse(b, b + size);  // the host is little-endian (x86-64)
    const bool is_signed = type[0] != 'u';
    if (type == "float" || type == "float32") out = read<float>(b);
    else if (type == "double" || type == "float64") out = read<double>(b);
    else if (size == 1) out = is_signed ? read<std::int8_t>(b) : read<std::uint8_t>(b);
    else if (size == 2) out = is_signed ? read<std::int16_t>(b) : read<std::uint16_t>(b);
    else out = is_signed ? read<std::int32_t>(b) : read<std::uint32_t>(b);
    return true;
  }
  template <typename T>
  static double read(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return static_cast<double>(v);
  }

  std::istream& in_;
  Format format_;
  int line_;
  std::vector<std::string> tokens_;
  size_t at_ = 0;
};

std::optional<MeshSoup> readPly(Reader& r, const std::vector<PlyElement>& elements, PlyRecords& records) {
  MeshSoup soup;
  std::map<std::string, int> panels;
  for (const PlyElement& e : elements) {
    auto column = [&](const std::string& name) {
      const auto it = std::find(e.properties.begin(), e.properties.end(), name);
      return it == e.properties.end() ? -1 : static_cast<int>(it - e.properties.begin());
    };
    const int x = column("x"), y = column("y"), z = column("z"), panel = column("panel");
    if (e.name == "vertex" && (x < 0 || y < 0 || z < 0)) return r.fail("the vertex element has no x, y and z");
    if (e.name == "face" && e.list < 0) return r.fail("the face element has no vertex index list");
    std::vector<double> scalar;
    std::vector<int> face;
    for (long i = 0; i < e.count; ++i) {
      std::string why;
      if (!records.read(e, scalar, face, why)) {
        if (!why.empty()) return r.fail(why, records.line());
        return r.fail("the file ends after " + std::to_string(i) + " of its " + std::to_string(e.count) + " '" + e.name + "' elements");
      }
      const int n = records.line();
      if (e.name == "vertex") {
        const Eigen::Vector3d p(scalar[static_cast<size_t>(x)], scalar[static_cast<size_t>(y)], scalar[static_cast<size_t>(z)]);
        if (!p.allFinite()) return r.nonFinite(n);
        soup.vertices.push_back(p);
      } else if (e.name == "face") {
        for (int v : face)
          if (v < 0 || v >= static_cast<int>(soup.vertices.size()))
            return r.fail("face refers to vertex " + std::to_string(v) + " of " + std::to_string(soup.vertices.size()), n);
        const std::string name = panel >= 0 ? "panel " + std::to_string(std::lround(scalar[static_cast<size_t>(panel)])) : "panel 0";
        soup.faces.push_back(std::move(face));
        soup.face_panel.push_back(panelIndex(soup, panels, name));
      }
    }
  }
  return soup;
}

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

// A binary STL (80-byte header, a triangle count, 50 bytes per triangle) must be as long as its
// count says; OpenMesh would read past the end. An ASCII STL starts with "solid".
bool stlSizeConsistent(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof head);
  if (std::string(head, std::min<std::streamsize>(5, in.gcount())) == "solid") return true;
  if (in.gcount() < 84) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, head + 80, 4);
  return 84 + 50.0 * count <= static_cast<double>(std::filesystem::file_size(path));
}

// STL (one panel, no shared vertices) through OpenMesh, once the caller has checked a binary
// file is as long as its header says. Its importer gives a face that would make the mesh
// non-manifold vertices of its own; the repair welds them back and finds the edge.
std::optional<MeshSoup> readStl(const std::string& path, Reader& r) {
  OpenMesh::PolyMesh_ArrayKernelT<> mesh;
  OpenMesh::IO::Options options;
  bool read = false;
  try {  // a broken header can make the reader reserve absurd sizes (std::bad_alloc)
    read = OpenMesh::IO::read_mesh(mesh, path, options);
  } catch (const std::exception&) {
    read = false;
  }
  if (!read) return r.fail("not a mesh OpenMesh can read (broken or truncated?)");
  MeshSoup soup;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    soup.vertices.emplace_back(p[0], p[1], p[2]);
    if (!soup.vertices.back().allFinite()) return r.nonFinite();
  }
  for (auto f : mesh.faces()) {
    std::vector<int> face;
    for (auto v : mesh.fv_range(f)) face.push_back(v.idx());
    soup.faces.push_back(std::move(face));
    soup.face_panel.push_back(0);
  }
  soup.panel_names = {"panel 0"};
  soup.indexed = false;
  return soup;
}

}  // namespace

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
    std::string magic, format_line;
    std::getline(in, magic);
    std::getline(in, format_line);
    if (magic.rfind("ply", 0) != 0) return r.fail("not a PLY file (no 'ply' on its first line)", 1);
    int n = 2;
    const auto elements = readPlyHeader(in, r, n);
    if (!elements) return std::nullopt;
    using Format = PlyRecords::Format;
    const Format format = format_line.find("ascii") != std::string::npos           ? Format::Ascii
                          : format_line.find("binary_big_endian") != std::string::npos ? Format::BigEndian
                                                                                        : Format::LittleEndian;
    if (format != Format::Ascii) {  // counts a binary file is too short for: refused before reading
      double least = 0;
      for (const PlyElement& e : *elements) least += static_cast<double>(e.count) * static_cast<double>(e.min_bytes);
      if (least > static_cast<double>(std::filesystem::file_size(path))) return r.fail("the file is shorter than its header says (truncated?)");
    }
    PlyRecords records(in, format, n);
    soup = readPly(r, *elements, records);
  } else if (ext == ".off") {
    soup = readAsciiOff(in, r);
  } else {
    if (!stlSizeConsistent(path)) return r.fail("a binary STL shorter than its triangle count says (truncated?)");
    soup = readStl(path, r);
  }
  if (soup && soup->faces.empty()) return r.fail("the file has no faces (is it empty, truncated or broken?)");
  return soup;
}

}  // namespace sf::io
