#include "io/cutting_drawing.h"

namespace sf::io {

PatternSheet drawCuttingSheet(const CuttingSheet& cutting) {
  PatternSheet sheet;
  sheet.title = "sketchfold cutting pattern, 1:1, millimetres";
  sheet.width_mm = cutting.width_mm;
  sheet.height_mm = cutting.height_mm;
  using Style = SheetPolyline::Style;
  for (const CuttingPiece& piece : cutting.pieces) {
    sheet.lines.push_back({piece.cut_line, Style::Cut, true, piece.name});
    for (const auto& run : piece.sewn) sheet.lines.push_back({run, Style::Sew, false, piece.name});
    for (const auto& fold : piece.folds) sheet.lines.push_back({fold, Style::Fold, false, piece.name});
    for (const Notch& notch : piece.notches) sheet.lines.push_back({notchShape(notch, cutting.options), Style::Notch, false, piece.name});
    sheet.lines.push_back({{piece.grainline[0], piece.grainline[1]}, Style::Grain, false, piece.name});
    for (size_t k = 0; k < piece.label.size(); ++k)
      sheet.texts.push_back({piece.label_at - Eigen::Vector2d(0, 6.0 * static_cast<double>(k)), k == 0 ? 5.0 : 4.0, piece.label[k]});
  }
  addScaleBar({20, 15}, sheet);
  return sheet;
}

}  // namespace sf::io
