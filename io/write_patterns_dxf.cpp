#include "io/atomic_file.h"
#include "io/write_patterns.h"

#include <iomanip>
#include <sstream>

namespace sf::io {
namespace {

// ASTM D6673 / AAMA layer numbers.
constexpr int kBoundaryLayer = 1, kGrainLayer = 7, kFoldLayer = 8, kSewLayer = 14;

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
};

std::string blockName(const std::string& piece) {
  std::string name;
  for (char c : piece) name += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return "PIECE_" + name;
}

}  // namespace

bool writePatternsDxf(const UnfoldResult& u, const std::string& path, std::string& error) {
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
  d.pair(70, 4);
  for (int layer : {kBoundaryLayer, kGrainLayer, kFoldLayer, kSewLayer}) {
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
  for (const Pattern& p : u.patterns) {
    auto at = [&](int v) { return Eigen::Vector2d(p.uv.row(v).transpose()); };
    d.pair(0, "BLOCK");
    d.pair(8, "0");
    d.pair(2, blockName(p.name));
    d.pair(70, 0);
    d.point(10, Eigen::Vector2d::Zero());
    d.pair(3, blockName(p.name));
    for (const auto& loop : p.panel.boundary_loops) {
      d.pair(0, "POLYLINE");
      d.pair(8, std::to_string(kBoundaryLayer));
      d.pair(66, 1);
      d.pair(70, 1);  // closed
      d.point(10, Eigen::Vector2d::Zero());
      for (int v : loop) {
        d.pair(0, "VERTEX");
        d.pair(8, std::to_string(kBoundaryLayer));
        d.point(10, at(v));
      }
      d.pair(0, "SEQEND");
      d.pair(8, std::to_string(kBoundaryLayer));
    }
    for (const PatternLine& l : p.lines) {
      if (l.kind == PatternLine::Kind::Sew) d.line(kSewLayer, at(l.a), at(l.b));
      else if (l.kind == PatternLine::Kind::Fold) d.line(kFoldLayer, at(l.a), at(l.b));
    }
    const auto grain = grainline(p);
    d.line(kGrainLayer, grain[0], grain[1]);
    d.pair(0, "TEXT");
    d.pair(8, std::to_string(kBoundaryLayer));
    d.point(10, labelPosition(p));
    d.pair(40, 5.0);
    d.pair(1, "Piece Name: " + p.name);
    d.pair(0, "ENDBLK");
    d.pair(8, "0");
  }
  d.pair(0, "ENDSEC");
  d.pair(0, "SECTION");
  d.pair(2, "ENTITIES");
  for (const Pattern& p : u.patterns) {
    d.pair(0, "INSERT");
    d.pair(8, "0");
    d.pair(2, blockName(p.name));
    d.point(10, Eigen::Vector2d::Zero());
  }
  d.pair(0, "ENDSEC");
  d.pair(0, "EOF");
  return writeFileAtomically(path, d.s.str(), error);
}

}  // namespace sf::io
