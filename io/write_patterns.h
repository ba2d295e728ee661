// The pattern sheet on disk, at 1:1 (1 mm on paper = 1 mm of material):
// - SVG: width/height in mm, viewBox in mm; each outline is a <path class="cut"> with
//   data-piece naming its pattern; sew lines dashed, fold lines dash-dotted, error-map fills;
// - PDF: one page of exactly the sheet's size, the same drawing (through Qt's PDF writer: needs a
//   QGuiApplication, e.g. on the "offscreen" platform);
// - DXF (R12, mm, the AAMA / ASTM D6673 layers) of the cutting sheet: one block per piece,
//   inserted at the origin; the cut line as one closed POLYLINE on layer 1, the sew line as a
//   closed POLYLINE on layer 14, notches on layer 4, the grainline on layer 7, fold lines on
//   layer 8, and the texts "Piece Name:", "Size:", "Quantity:", "Material:" on layer 1.
// Each returns false with `error` set on failure; files are written atomically.
#pragma once

#include "cutting/cutting_pattern.h"
#include "io/pattern_sheet.h"

#include <string>

namespace sf::io {

bool writePatternsSvg(const PatternSheet& sheet, const std::string& path, std::string& error);
bool writePatternsPdf(const PatternSheet& sheet, const std::string& path, std::string& error);
bool writePatternsDxf(const CuttingSheet& cutting, const std::string& path, std::string& error);

// The sheet tiled at 100 % on pages of `paper` (portrait, 10 mm margins): tiles overlap by 10 mm
// (dashed lines mark where), each page has a 50 mm black test square and its label (row letter
// from the top, column number from the left) in a band at its bottom; pages with nothing of the
// sheet on them are left out.
enum class Paper { A4, Letter };
bool writeTiledPdf(const PatternSheet& sheet, Paper paper, const std::string& path, std::string& error);

}  // namespace sf::io
