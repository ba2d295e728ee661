#include "app/gui/fidelity_summary.h"

namespace sf::gui {

QString fidelitySummary(const UnfoldResult& u, double percent_developable) {
  int distorted = 0;
  for (const Pattern& p : u.patterns) distorted += patternDistorted(p.figures) ? 1 : 0;
  QString text = QString("%1 pattern(s), worst area error %2 %, edge p95 %3 %")
                     .arg(u.patterns.size())
                     .arg(100 * u.worst_area_error, 0, 'f', 1)
                     .arg(100 * u.worst_edge_error_p95, 0, 'f', 1);
  if (distorted > 0) text += QString(" (%1 out of tolerance)").arg(distorted);
  return text + QString("; %1 % developable").arg(percent_developable, 0, 'f', 1);
}

}  // namespace sf::gui
