#include "io/atomic_file.h"
#include "io/write_patterns.h"

#include <iomanip>
#include <sstream>

namespace sf::io {
namespace {

const char* styleClass(SheetPolyline::Style s) {
  switch (s) {
    case SheetPolyline::Style::Cut: return "cut";
    case SheetPolyline::Style::Sew: return "sew";
    case SheetPolyline::Style::Fold: return "fold";
    case SheetPolyline::Style::Grain: return "grain";
    case SheetPolyline::Style::Bar: return "scalebar";
    case SheetPolyline::Style::Notch: return "notch";
  }
  return "cut";
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

bool writePatternsSvg(const PatternSheet& sheet, const std::string& path, Diagnostics& diag) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(4);
  const double h = sheet.height_mm;
  auto point = [&](const Eigen::Vector2d& p) { s << p.x() << ' ' << h - p.y(); };  // SVG's y points down
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << sheet.width_mm << "mm\" height=\"" << h << "mm\" viewBox=\"0 0 "
    << sheet.width_mm << ' ' << h << "\">\n"
    << "<title>" << escaped(sheet.title) << "</title>\n"
    << "<style>path{fill:none;stroke-linejoin:round} .cut{stroke:#000;stroke-width:0.35} "
       ".sew{stroke:#1f4fbf;stroke-width:0.35;stroke-dasharray:2 1.2} .fold{stroke:#c0202a;stroke-width:0.35;stroke-dasharray:4 1 1 1} "
       ".grain{stroke:#444;stroke-width:0.3;marker-end:url(#arrow)} .scalebar{stroke:#000;stroke-width:0.4} "
       ".notch{stroke:#000;stroke-width:0.35} "
       "text{font-family:sans-serif;fill:#000}</style>\n"
    << "<defs><marker id=\"arrow\" viewBox=\"0 0 6 6\" refX=\"5\" refY=\"3\" markerWidth=\"6\" markerHeight=\"6\" orient=\"auto\">"
       "<path d=\"M0 0 L6 3 L0 6 z\" style=\"fill:#444;stroke:none\"/></marker></defs>\n";
  s << "<g id=\"errormap\" stroke-width=\"0.05\">\n";
  for (const SheetTriangle& t : sheet.fills) {
    char colour[8];
    std::snprintf(colour, sizeof colour, "#%02x%02x%02x", t.fill[0], t.fill[1], t.fill[2]);
    s << "<polygon fill=\"" << colour << "\" stroke=\"" << colour << "\" points=\"";
    for (int k = 0; k < 3; ++k) {
      point(t.corners[static_cast<size_t>(k)]);
      s << (k < 2 ? " " : "");
    }
    s << "\"/>\n";
  }
  s << "</g>\n<g id=\"lines\">\n";
  for (const SheetPolyline& l : sheet.lines) {
    s << "<path class=\"" << styleClass(l.style) << '"';
    if (!l.piece.empty()) s << " data-piece=\"" << escaped(l.piece) << '"';
    s << " d=\"";
    for (size_t i = 0; i < l.points.size(); ++i) {
      s << (i == 0 ? "M" : " L");
      point(l.points[i]);
    }
    s << (l.closed ? " Z" : "") << "\"/>\n";
  }
  s << "</g>\n<g id=\"labels\">\n";
  for (const SheetText& t : sheet.texts) {
    s << "<text x=\"" << t.at.x() << "\" y=\"" << h - t.at.y() << "\" font-size=\"" << t.height_mm << "\">" << escaped(t.text)
      << "</text>\n";
  }
  s << "</g>\n</svg>\n";
  return writeFileAtomically(path, s.str(), diag);
}

}  // namespace sf::io
