#include "app/render/pattern_painter.h"

#include <QPainterPath>

#include <cmath>

namespace sf::render {

using namespace io;  // the sheets, colours and writers drawn here are io's
namespace {

QPen penFor(SheetPolyline::Style s) {
  QPen pen(Qt::black, 0.35);
  pen.setJoinStyle(Qt::RoundJoin);
  switch (s) {
    case SheetPolyline::Style::Cut: break;
    case SheetPolyline::Style::Sew:
      pen.setColor(QColor(0x1f, 0x4f, 0xbf));
      pen.setDashPattern({2 / 0.35, 1.2 / 0.35});
      break;
    case SheetPolyline::Style::Fold:
      pen.setColor(QColor(0xc0, 0x20, 0x2a));
      pen.setDashPattern({4 / 0.35, 1 / 0.35, 1 / 0.35, 1 / 0.35});
      break;
    case SheetPolyline::Style::Grain: pen.setColor(QColor(0x44, 0x44, 0x44)), pen.setWidthF(0.3); break;
    case SheetPolyline::Style::Bar: pen.setWidthF(0.4); break;
    case SheetPolyline::Style::Notch: break;
  }
  return pen;
}

}  // namespace

void paintPatternSheet(QPainter& p, const PatternSheet& sheet, double dots_per_mm) {
  p.save();
  // Painter units: millimetres with y up, like the sheet.
  p.scale(dots_per_mm, -dots_per_mm);
  p.translate(0, -sheet.height_mm);
  p.setRenderHint(QPainter::Antialiasing);
  auto at = [](const Eigen::Vector2d& v) { return QPointF(v.x(), v.y()); };
  for (const SheetTriangle& t : sheet.fills) {
    const QColor c(t.fill[0], t.fill[1], t.fill[2]);
    p.setPen(QPen(c, 0.05));
    p.setBrush(c);
    const QPointF corners[3] = {at(t.corners[0]), at(t.corners[1]), at(t.corners[2])};
    p.drawPolygon(corners, 3);
  }
  p.setBrush(Qt::NoBrush);
  for (const SheetPolyline& l : sheet.lines) {
    p.setPen(penFor(l.style));
    QPainterPath path;
    for (size_t i = 0; i < l.points.size(); ++i) i == 0 ? path.moveTo(at(l.points[i])) : path.lineTo(at(l.points[i]));
    if (l.closed) path.closeSubpath();
    p.drawPath(path);
  }
  p.setPen(Qt::black);
  for (const SheetText& t : sheet.texts) {
    QFont font("Sans");
    font.setPixelSize(std::max(1, static_cast<int>(std::lround(t.height_mm * dots_per_mm))));
    p.save();
    p.translate(at(t.at));
    p.scale(1 / dots_per_mm, -1 / dots_per_mm);  // text upright, sized in device pixels
    p.setFont(font);
    p.drawText(QPointF(0, 0), QString::fromStdString(t.text));
    p.restore();
  }
  p.restore();
}

}  // namespace sf::render
