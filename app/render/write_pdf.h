// The pattern sheet drawn to PDF at 1:1 (1 mm on paper = 1 mm of material) through Qt's PDF
// writer, which needs a QGuiApplication (e.g. on the "offscreen" platform): one page of exactly
// the sheet's size, the same drawing as the SVG (io/write_patterns.h), or the sheet tiled on
// office paper. Each returns false, with a Code::Io error naming the
// file, on failure; files are written atomically.
#pragma once

#include "diagnostics/diagnostic.h"
#include "io/pattern_sheet.h"

#include <string>

namespace sf::render {

bool writePatternsPdf(const io::PatternSheet& sheet, const std::string& path, Diagnostics& diag);

// The sheet tiled at 100 % on pages of `paper` (portrait, 10 mm margins): tiles overlap by 10 mm
// (dashed lines mark where), each page has a 50 mm black test square and its label (row letter
// from the top, column number from the left) in a band at its bottom; pages with nothing of the
// sheet on them are left out.
enum class Paper { A4, Letter };
bool writeTiledPdf(const io::PatternSheet& sheet, Paper paper, const std::string& path, Diagnostics& diag);

}  // namespace sf::render
