// The pattern sheet on disk, at 1:1 (1 mm on paper = 1 mm of material); the PDF is drawn
// (app/render/write_pdf.h):
// - SVG: width/height in mm, viewBox in mm; each outline is a <path class="cut"> with
//   data-piece naming its pattern; sew lines dashed, fold lines dash-dotted, error-map fills;
// - DXF (R12, mm, the AAMA / ASTM D6673 layers) of the cutting sheet: one block per piece,
//   inserted at the origin; the cut line as one closed POLYLINE on layer 1, the sew line as a
//   closed POLYLINE on layer 14, notches on layer 4, the grainline on layer 7, fold lines on
//   layer 8, and the texts "Piece Name:", "Size:", "Quantity:", "Material:" on layer 1.
// Each returns false, with a Code::Io error naming the file, on failure; files are written atomically.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "io/pattern_sheet.h"

#include <string>

namespace sf::io {

bool writePatternsSvg(const PatternSheet& sheet, const std::string& path, Diagnostics& diag);
bool writePatternsDxf(const CuttingSheet& cutting, const std::string& path, Diagnostics& diag);

}  // namespace sf::io
