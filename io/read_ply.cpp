#include "io/mesh_file_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <istream>
#include <vector>

namespace sf::io::detail {
namespace {

// PLY (ASCII or binary): a vertex element with x, y, z and a face element with a vertex index
// list and an optional integer property `panel`; other elements and properties are skipped.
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

std::optional<MeshSoup> readElements(Reader& r, const std::vector<PlyElement>& elements, PlyRecords& records) {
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

}  // namespace

std::optional<MeshSoup> readPly(std::istream& in, const std::string& path, Reader& r) {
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
  return readElements(r, *elements, records);
}

}  // namespace sf::io::detail
