// The step on a stroke's own loops: a hand-closed outline's end joined to its start, and the
// small loops of a pen crossing its own line cut out (sketch/stroke_loops.h).
#include "sketch/conditioning_steps.h"

#include "sketch/stroke_loops.h"
#include "sketch/validate_sketch.h"

#include <algorithm>

namespace sf::conditioning {

// First of all, so that smoothing, snapping and validation see the loop the designer meant: a
// silhouette traced round past its start, overlapping its first millimetres, was refused as
// crossing itself.
void cutHandLoops(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews)
    for (Stroke& s : sketch.view(v).strokes) {
      if (s.points.size() < 4 || s.points.size() > kMaxStrokePoints) continue;
      const std::vector<Eigen::Vector2d> before = s.points;
      const int joined = s.closed ? joinLoopEnds(s.points, kOntoOutline_mm, kMaxLoopOverrun_mm) : 0;
      const int cut = cutSmallLoops(s.points, s.closed, kEndReach_mm);
      if (joined == 0 && cut == 0) continue;
      StrokeConditioning& e = entry(log, s);
      e.points_before = static_cast<int>(before.size());
      e.loops_cut = true;
      e.moved_mm = std::max(e.moved_mm, moved(before, s.points, s.closed));
    }
}

}  // namespace sf::conditioning
