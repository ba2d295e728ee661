#include "app/render/write_pdf.h"

#include "app/render/pattern_painter.h"
#include "app/render/pdf_file.h"

namespace sf::render {

bool writePatternsPdf(const io::PatternSheet& sheet, const std::string& path, Diagnostics& diag) {
  const QPageSize page(QSizeF(sheet.width_mm, sheet.height_mm), QPageSize::Millimeter, "sheet", QPageSize::ExactMatch);
  return writePdfFile(path, QString::fromStdString(sheet.title), page, diag,
                      [&](QPdfWriter& pdf, QPainter& p) { paintPatternSheet(p, sheet, pdf.resolution() / 25.4); });
}

}  // namespace sf::render
