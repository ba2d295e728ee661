// Drawing the pattern sheet with a QPainter: the PDF writer and the application's pattern view
// show the same picture.
#pragma once

#include "io/pattern_sheet.h"

#include <QPainter>

namespace sf::render {

// Draws the sheet with its lower left corner at the painter's origin, `dots_per_mm` device
// units per sheet millimetre (y flipped so the sheet's y points up on the page).
void paintPatternSheet(QPainter& painter, const io::PatternSheet& sheet, double dots_per_mm);

}  // namespace sf::render
