#include "hull/exact_mesh.h"

#include <CGAL/Polygon_2_algorithms.h>

namespace sf::hull {

ViewRegion buildViewRegion(const Sketch& sketch, View view) {
  ViewRegion region;
  region.view = view;
  const auto& strokes = sketch.view(view).strokes;
  for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
    if (strokes[i].type != StrokeType::Silhouette) continue;
    RegionOutline r;
    r.stroke = i;
    r.outline = Outline::fromStroke(strokes[i]);
    const int n = r.outline.size();
    const bool ccw = signedArea(r.outline.points) > 0;
    for (int k = 0; k < n; ++k) {
      // Reversing the point order maps segment k (k -> k+1) onto reversed segment n-2-k (mod n).
      const int src = ccw ? k : n - 1 - k;
      r.polygon.emplace_back(r.outline.point(src).x(), r.outline.point(src).y());
      r.ccw_segment.push_back(ccw ? k : ((n - 2 - k) % n + n) % n);
    }
    region.outlines.push_back(std::move(r));
  }
  // Nesting: an outline inside an odd number of others is a hole (a handle opening, say).
  for (auto& r : region.outlines) {
    int depth = 0;
    for (const auto& other : region.outlines) {
      if (&other == &r) continue;
      if (CGAL::bounded_side_2(other.polygon.begin(), other.polygon.end(), r.polygon.front(), EK()) ==
          CGAL::ON_BOUNDED_SIDE)
        ++depth;
    }
    r.hole = depth % 2 == 1;
  }
  return region;
}

}  // namespace sf::hull
