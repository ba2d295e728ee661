#include "sketch/conditioning.h"

#include "sketch/conditioning_steps.h"
#include "sketch/outline.h"
#include "sketch/symmetry.h"

#include <algorithm>
#include <cstdio>

namespace sf {
namespace conditioning {

std::string mm(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", x);
  return text;
}

double moved(const std::vector<Eigen::Vector2d>& before, const std::vector<Eigen::Vector2d>& after, bool closed) {
  double worst = 0;
  for (const Eigen::Vector2d& p : before) worst = std::max(worst, distanceToPolyline(after, closed, p));
  return worst;
}

StrokeConditioning& entry(std::map<std::string, StrokeConditioning>& log, const Stroke& s) {
  StrokeConditioning& e = log[s.id];
  if (e.stroke.empty()) e.stroke = s.id, e.points_before = static_cast<int>(s.points.size());
  return e;
}

bool smoothedTrace(const std::map<std::string, StrokeConditioning>& log, const Stroke& s) {
  const auto it = log.find(s.id);
  return it != log.end() && it->second.smoothed;
}

std::pair<double, double> span(const std::vector<Eigen::Vector2d>& points, int c) {
  double lo = 1e300, hi = -1e300;
  for (const Eigen::Vector2d& p : points) lo = std::min(lo, p[c]), hi = std::max(hi, p[c]);
  return {lo, hi};
}

}  // namespace conditioning

Sketch conditionSketch(Sketch sketch, ConditioningReport& report, Diagnostics& diag) {
  std::map<std::string, StrokeConditioning> log;
  conditioning::cutHandLoops(sketch, log);
  conditioning::smoothTraces(sketch, log, diag);
  sketch = symmetrizeOutlines(std::move(sketch), diag);
  conditioning::snapExtents(sketch, log, diag);
  conditioning::snapVertexCoordinates(sketch, log);
  conditioning::levelExtentRuns(sketch, log);
  conditioning::levelPairs(sketch, log);
  conditioning::closeSlivers(sketch, log);
  conditioning::bordersOntoOutlines(sketch, log, diag);
  conditioning::seamsOntoOutlines(sketch, log);
  conditioning::trimOvershoots(sketch, log);
  conditioning::apexesToSeamEnds(sketch, log);
  conditioning::snapStrokeEnds(sketch, log);
  sketch = mirrorForSymmetry(std::move(sketch));
  report.strokes.clear();
  for (View v : kAllViews)
    for (const Stroke& s : sketch.view(v).strokes) {
      auto it = log.find(s.id);
      if (it == log.end()) continue;
      it->second.points_after = static_cast<int>(s.points.size());
      report.strokes.push_back(it->second);
      log.erase(it);  // a duplicate id (refused by the loader) is reported once
    }
  return sketch;
}

Sketch asModelled(const Sketch& drawn) {
  ConditioningReport report;
  Diagnostics said;
  return conditionSketch(withoutRepeatedPoints(drawn), report, said);
}

}  // namespace sf
