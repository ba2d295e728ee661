#include "app/render/write_pdf.h"

#include "app/render/pattern_painter.h"
#include "app/render/pdf_file.h"

#include <algorithm>
#include <cmath>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's
namespace {

constexpr double kMargin_mm = 10;    // unprinted border of the page (printers' own margin)
constexpr double kBand_mm = 62;      // at the bottom of each page: the test square and the page label
constexpr double kOverlap_mm = 10;   // what neighbouring tiles share, to align them
constexpr double kTestSquare_mm = 50;

std::string rowName(int row) {
  std::string name;
  for (int r = row + 1; r > 0; r = (r - 1) / 26) name.insert(name.begin(), static_cast<char>('A' + (r - 1) % 26));
  return name;
}

// Whether segment a-b passes through the rectangle [lo, hi] (Liang-Barsky).
bool crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (int k = 0; k < 2; ++k) {
    for (const auto& [p, q] : {std::pair{-d[k], a[k] - lo[k]}, std::pair{d[k], hi[k] - a[k]}}) {
      if (p == 0) {
        if (q < 0) return false;
        continue;
      }
      const double t = q / p;
      if (p < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

bool drawsIn(const PatternSheet& sheet, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  for (const SheetPolyline& l : sheet.lines) {
    const size_t n = l.points.size();
    for (size_t i = 0; i + 1 < n + (l.closed ? 1 : 0); ++i)
      if (crosses(l.points[i], l.points[(i + 1) % n], lo, hi)) return true;
  }
  for (const SheetText& t : sheet.texts)
    if ((t.at.array() >= lo.array()).all() && (t.at.array() <= hi.array()).all()) return true;
  return false;
}

}  // namespace

bool writeTiledPdf(const PatternSheet& sheet, Paper paper, const std::string& path, Diagnostics& diag) {
  const QPageSize size(paper == Paper::A4 ? QPageSize::A4 : QPageSize::Letter);
  const QSizeF page = size.size(QPageSize::Millimeter);
  const double cw = page.width() - 2 * kMargin_mm, ch = page.height() - 2 * kMargin_mm - kBand_mm;
  const double sx = cw - kOverlap_mm, sy = ch - kOverlap_mm;
  const int columns = std::max(1, static_cast<int>(std::ceil((sheet.width_mm - kOverlap_mm) / sx)));
  const int rows = std::max(1, static_cast<int>(std::ceil((sheet.height_mm - kOverlap_mm) / sy)));
  struct Tile {
    int row, column;
    double x0, y1;  // the sheet region's left and top (mm)
  };
  std::vector<Tile> tiles;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c) {
      const double x0 = c * sx, y1 = sheet.height_mm - r * sy;
      if (drawsIn(sheet, {x0, y1 - ch}, {x0 + cw, y1})) tiles.push_back({r, c, x0, y1});
    }
  const QString title = QString::fromStdString(sheet.title) + (paper == Paper::A4 ? ", A4 tiles" : ", letter tiles");
  return writePdfFile(path, title, size, diag, [&](QPdfWriter& pdf, QPainter& p) {
    const double dpm = pdf.resolution() / 25.4;
    auto mm = [&](double x, double y) { return QPointF(x * dpm, y * dpm); };  // page mm from the top left
    QFont font("Sans");
    for (size_t i = 0; i < tiles.size(); ++i) {
      const Tile& t = tiles[i];
      if (i > 0) pdf.newPage();
      p.save();
      p.setClipRect(QRectF(mm(kMargin_mm, kMargin_mm), mm(kMargin_mm + cw, kMargin_mm + ch)));
      p.translate(mm(kMargin_mm - t.x0, kMargin_mm + t.y1 - sheet.height_mm));
      paintPatternSheet(p, sheet, dpm);
      p.restore();
      // The tile's frame, and where its neighbours' overlap begins.
      p.setPen(QPen(QColor(150, 150, 150), 0.2 * dpm));
      p.drawRect(QRectF(mm(kMargin_mm, kMargin_mm), mm(kMargin_mm + cw, kMargin_mm + ch)));
      QPen overlap(QColor(120, 120, 120), 0.2 * dpm, Qt::DashLine);
      p.setPen(overlap);
      if (t.column + 1 < columns) p.drawLine(mm(kMargin_mm + cw - kOverlap_mm, kMargin_mm), mm(kMargin_mm + cw - kOverlap_mm, kMargin_mm + ch));
      if (t.column > 0) p.drawLine(mm(kMargin_mm + kOverlap_mm, kMargin_mm), mm(kMargin_mm + kOverlap_mm, kMargin_mm + ch));
      if (t.row + 1 < rows) p.drawLine(mm(kMargin_mm, kMargin_mm + ch - kOverlap_mm), mm(kMargin_mm + cw, kMargin_mm + ch - kOverlap_mm));
      if (t.row > 0) p.drawLine(mm(kMargin_mm, kMargin_mm + kOverlap_mm), mm(kMargin_mm + cw, kMargin_mm + kOverlap_mm));
      // The band: the 50 mm test square and the page's label.
      const double band_top = page.height() - kMargin_mm - kTestSquare_mm;
      p.fillRect(QRectF(mm(kMargin_mm, band_top), mm(kMargin_mm + kTestSquare_mm, band_top + kTestSquare_mm)), Qt::black);
      p.setPen(Qt::black);
      font.setPixelSize(static_cast<int>(std::lround(12 * dpm)));
      p.setFont(font);
      const std::string label = rowName(t.row) + std::to_string(t.column + 1);
      p.drawText(mm(kMargin_mm + kTestSquare_mm + 10, band_top + 14), QString::fromStdString(label));
      font.setPixelSize(static_cast<int>(std::lround(3.5 * dpm)));
      p.setFont(font);
      const QString lines[] = {
          QString("page %1 of %2: row %3 of %4 (A at the top), column %5 of %6").arg(i + 1).arg(tiles.size()).arg(QString::fromStdString(rowName(t.row))).arg(QString::fromStdString(rowName(rows - 1))).arg(t.column + 1).arg(columns),
          "Print at 100 % (no fit to page). The black square must measure 50 mm.",
          "Overlap the pages along the dashed lines (10 mm) and tape them."};
      for (int k = 0; k < 3; ++k) p.drawText(mm(kMargin_mm + kTestSquare_mm + 10, band_top + 26 + 7 * k), lines[k]);
    }
  });
}

}  // namespace sf::render
