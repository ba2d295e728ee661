#include "app/render/pattern_painter.h"
#include "app/render/write_pdf.h"
#include "io/atomic_file.h"

#include <QFile>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's

bool writePatternsPdf(const PatternSheet& sheet, const std::string& path, Diagnostics& diag) {
  // Written to a temporary file and renamed, like every other output.
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly)) return cannotWrite(diag, path, file.errorString().toStdString());
  {
    QPdfWriter pdf(&file);
    pdf.setTitle(QString::fromStdString(sheet.title));
    pdf.setCreator("sketchfold");
    pdf.setPageSize(QPageSize(QSizeF(sheet.width_mm, sheet.height_mm), QPageSize::Millimeter, "sheet", QPageSize::ExactMatch));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(1200);
    QPainter p(&pdf);
    if (!p.isActive()) return cannotWrite(diag, path, "Qt cannot draw a PDF on it");
    paintPatternSheet(p, sheet, pdf.resolution() / 25.4);
  }
  if (!file.commit()) return cannotWrite(diag, path, file.errorString().toStdString());
  return true;
}

}  // namespace sf::render
