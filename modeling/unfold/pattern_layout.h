// Placing the patterns on one sheet: each turned (never mirrored) to match how its panel
// looks in the front view, then packed in rows without overlap. Sheet mm, y up, from (0, 0).
#pragma once

#include <vector>

namespace sf {

struct Pattern;

struct SheetExtent {
  double width_mm = 0, height_mm = 0;
};

inline constexpr double kSheetMarginMm = 20;   // around the sheet, room for the scale bar and legend below
inline constexpr double kPatternGapMm = 15;    // between patterns, room for a label

// Moves every Pattern::uv by a rotation and a translation (rows at most the wider of 1 m and the
// widest pattern); returns the sheet's extent, margins included. Every pattern needs a uv.
SheetExtent layOutPatterns(std::vector<Pattern>& patterns);

}  // namespace sf
