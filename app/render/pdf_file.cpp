#include "app/render/pdf_file.h"

#include "io/atomic_file.h"

#include <QSaveFile>

namespace sf::render {

bool writePdfFile(const std::string& path, const QString& title, const QPageSize& page, Diagnostics& diag,
                  const std::function<void(QPdfWriter&, QPainter&)>& paint) {
  QSaveFile file(QString::fromStdString(path));
  if (!file.open(QIODevice::WriteOnly)) return io::cannotWrite(diag, path, file.errorString().toStdString());
  {
    QPdfWriter pdf(&file);
    pdf.setTitle(title);
    pdf.setCreator("sketchfold");
    pdf.setPageSize(page);
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setResolution(1200);
    QPainter p(&pdf);
    if (!p.isActive()) return io::cannotWrite(diag, path, "Qt cannot draw a PDF on it");
    paint(pdf, p);
  }
  if (!file.commit()) return io::cannotWrite(diag, path, file.errorString().toStdString());
  return true;
}

}  // namespace sf::render
