// The cutting sheet (cutting/cutting_pattern.h) as drawing primitives, for the SVG, PDF and tiled
// PDF writers and the application's Patterns tab: cut lines solid, sew lines dashed where they
// are not the cut line, fold lines, notches, grainlines, labels and a 100 mm scale bar; no
// error fill. Sheet millimetres, y up.
#pragma once

#include "cutting/cutting_pattern.h"
#include "io/pattern_sheet.h"

namespace sf::io {

PatternSheet drawCuttingSheet(const CuttingSheet& cutting);

}  // namespace sf::io
