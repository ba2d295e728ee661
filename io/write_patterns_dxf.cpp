#include "io/atomic_file.h"
#include "io/write_patterns.h"

#include <iomanip>
#include <sstream>

namespace sf::io {
namespace {

// ASTM D6673 / AAMA layer numbers.
constexpr int kBoundaryLayer = 1, kNotchLayer = 4, kGrainLayer = 7, kFoldLayer = 8, kSewLayer = 14;

struct Dxf {
  std::ostringstream s;
  Dxf() { s << std::fixed << std::setprecision(4); }
  void pair(int code, const std::string& value) { s << code << '\n' << value << '\n'; }
  void pair(int code, int value) { s << code << '\n' << value << '\n'; }
  void pair(int code, double value) { s << code << '\n' << value << '\n'; }
  void point(int base, const Eigen::Vector2d& p) {
    pair(base, p.x());
    pair(base + 10, p.y());
    pair(base + 20, 0.0);
  }
  void line(int layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    pair(0, "LINE");
    pair(8, std::to_string(layer));
    point(10, a);
    point(11, b);
  }
  void polyline(int layer, const std::vector<Eigen::Vector2d>& points, bool closed) {
    pair(0, "POLYLINE");
    pair(8, std::to_string(layer));
    pair(66, 1);
    pair(70, closed ? 1 : 0);
    point(10, Eigen::Vector2d::Zero());
    for (const Eigen::Vector2d& q : points) {
      pair(0, "VERTEX");
      pair(8, std::to_string(layer));
      point(10, q);
    }
    pair(0, "SEQEND");
    pair(8, std::to_string(layer));
  }
  void text(int layer, const Eigen::Vector2d& at, double height, const std::string& value) {
    pair(0, "TEXT");
    pair(8, std::to_string(layer));
    point(10, at);
    pair(40, height);
    pair(1, value);
  }
};

// Unique per piece (two pieces may share a name), and plain ASCII.
std::string blockName(size_t index, const std::string& piece) {
  std::string name = std::to_string(index) + "_";
  for (char c : piece) name += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return "PIECE_" + name;
}

}  // namespace

bool writePatternsDxf(const CuttingSheet& cutting, const std::string& path, Diagnostics& diag) {
  Dxf d;
  d.pair(0, "SECTION");
  d.pair(2, "HEADER");
  d.pair(9, "$ACADVER");
  d.pair(1, "AC1009");
  d.pair(9, "$INSUNITS");
  d.pair(70, 4);  // millimetres
  d.pair(0, "ENDSEC");
  d.pair(0, "SECTION");
  d.pair(2, "TABLES");
  d.pair(0, "TABLE");
  d.pair(2, "LAYER");
  d.pair(70, 5);
  for (int layer : {kBoundaryLayer, kNotchLayer, kGrainLayer, kFoldLayer, kSewLayer}) {
    d.pair(0, "LAYER");
    d.pair(2, std::to_string(layer));
    d.pair(70, 0);
    d.pair(62, 7);
    d.pair(6, "CONTINUOUS");
  }
  d.pair(0, "ENDTAB");
  d.pair(0, "ENDSEC");
  d.pair(0, "SECTION");
  d.pair(2, "BLOCKS");
  for (size_t i = 0; i < cutting.pieces.size(); ++i) {
    const CuttingPiece& p = cutting.pieces[i];
    d.pair(0, "BLOCK");
    d.pair(8, "0");
    d.pair(2, blockName(i, p.name));
    d.pair(70, 0);
    d.point(10, Eigen::Vector2d::Zero());
    d.pair(3, blockName(i, p.name));
    d.polyline(kBoundaryLayer, p.cut_line, true);
    d.polyline(kSewLayer, p.sew_line, true);
    for (const Notch& notch : p.notches) d.polyline(kNotchLayer, notchShape(notch, cutting.options), false);
    for (const auto& fold : p.folds) d.polyline(kFoldLayer, fold, false);
    d.line(kGrainLayer, p.grainline[0], p.grainline[1]);
    const std::string quantity = std::to_string(p.quantity) + (p.mirrored ? " (pair)" : "");
    const std::pair<const char*, std::string> texts[] = {
        {"Piece Name: ", p.name}, {"Size: ", cutting.size}, {"Quantity: ", quantity}, {"Material: ", cutting.material}};
    for (size_t k = 0; k < 4; ++k) d.text(kBoundaryLayer, p.label_at - Eigen::Vector2d(0, 6.0 * static_cast<double>(k)), 4.0, texts[k].first + texts[k].second);
    d.pair(0, "ENDBLK");
    d.pair(8, "0");
  }
  d.pair(0, "ENDSEC");
  d.pair(0, "SECTION");
  d.pair(2, "ENTITIES");
  for (size_t i = 0; i < cutting.pieces.size(); ++i) {
    d.pair(0, "INSERT");
    d.pair(8, "0");
    d.pair(2, blockName(i, cutting.pieces[i].name));
    d.point(10, Eigen::Vector2d::Zero());
  }
  d.pair(0, "ENDSEC");
  d.pair(0, "EOF");
  return writeFileAtomically(path, d.s.str(), diag);
}

}  // namespace sf::io
