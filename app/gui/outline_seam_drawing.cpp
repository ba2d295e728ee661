#include "app/gui/outline_seam_drawing.h"

#include "sketch/outline.h"
#include "sketch/outline_seams.h"

#include <QStringList>

namespace sf::gui {

std::vector<Eigen::Vector2d> insetIntoOutlines(const Sketch& sketch, View view, const std::vector<Eigen::Vector2d>& points, double inset_mm) {
  const std::vector<Outline> outlines = silhouetteOutlines(sketch, view);
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    const OutlinePoint at = nearestOnOutlines(outlines, p);
    if (at.outline < 0 || at.at.distance > kSeamOnOutline_mm) {  // a part off the outline is drawn as it is
      out.push_back(p);
      continue;
    }
    const Outline& o = outlines[static_cast<size_t>(at.outline)];
    const Eigen::Vector2d d = (o.next(at.at.segment) - o.point(at.at.segment)).normalized();
    Eigen::Vector2d n(-d.y(), d.x());
    if (!insideOutlines(outlines, at.at.point + 1e-3 * n)) n = -n;
    out.push_back(at.at.point + inset_mm * n);
  }
  return out;
}

QString outlineSeamLabel(const Sketch& sketch, View view) {
  QStringList others;
  for (View v : kAllViews) {
    if (v == view) continue;
    for (const Stroke& s : sketch.view(v).strokes)
      if (s.type == StrokeType::Silhouette) {
        others << viewName(v);
        break;
      }
  }
  const QString views = others.isEmpty() ? QString("no other view's") : others.join(" and ") + (others.size() > 1 ? " views'" : " view's");
  return QString("cuts this outline's wall from the %1 walls").arg(views);
}

Eigen::Vector2d outlineSeamLabelPoint(const Sketch& sketch, View view, const Stroke& seam, double inset_mm) {
  const PolylineArclength arc(seam.points, seam.closed);
  return insetIntoOutlines(sketch, view, {arc.pointAt(arc.total() / 2)}, inset_mm)[0];
}

std::set<std::string> outlineSeamIds(const Sketch& sketch, View view) {
  std::set<std::string> ids;
  for (const Stroke& s : sketch.view(view).strokes)
    if (isOutlineSeam(sketch, view, s)) ids.insert(s.id);
  return ids;
}

}  // namespace sf::gui
