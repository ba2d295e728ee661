// The pattern sheet on disk, at 1:1 (1 mm on paper = 1 mm of material):
// - SVG: width/height in mm, viewBox in mm; each outline is a <path class="cut"> with
//   data-piece naming its pattern; sew lines dashed, fold lines dash-dotted, error-map fills;
// - PDF: one page of exactly the sheet's size, the same drawing (through Qt's PDF writer: needs a
//   QGuiApplication, e.g. on the "offscreen" platform);
// - DXF (R12, mm, in the spirit of ASTM D6673 / AAMA): one block per piece, inserted at the
//   origin; boundary on layer 1, fold lines on layer 8, sew lines on layer 14, grainline on
//   layer 7, the piece name as text on layer 1.
// Each returns false with `error` set on failure; files are written atomically.
#pragma once

#include "io/pattern_sheet.h"

#include <string>

namespace sf::io {

bool writePatternsSvg(const PatternSheet& sheet, const std::string& path, std::string& error);
bool writePatternsPdf(const PatternSheet& sheet, const std::string& path, std::string& error);
bool writePatternsDxf(const UnfoldResult& unfolding, const std::string& path, std::string& error);

}  // namespace sf::io
