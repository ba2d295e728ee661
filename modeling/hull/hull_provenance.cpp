#include "hull/hull_provenance.h"

namespace sf::hull {

std::vector<HullSource> tagHullSources(const ExactMesh& mesh, const std::array<ViewRegion, 3>& regions) {
  std::vector<HullSource> sources(mesh.number_of_faces() + mesh.number_of_removed_faces());
  for (auto f : mesh.faces()) {
    std::array<EK::Point_3, 3> p;
    int i = 0;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[static_cast<size_t>(i++)] = mesh.point(v);
    const EK::Vector_3 n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
    for (const ViewRegion& region : regions) {
      if (region.empty()) continue;
      const ViewFrame frame = ViewFrame::of(region.view);
      if (n[frame.depth_axis] != 0) continue;  // not parallel to this view's line of sight
      const EK::Point_2 a = toCanvas(frame, p[0]), b = toCanvas(frame, p[1]), c = toCanvas(frame, p[2]);
      const EK::Point_2 mid = CGAL::centroid(a, b, c);
      bool found = false;
      for (const RegionOutline& r : region.outlines) {
        const size_t m = r.polygon.size();
        for (size_t k = 0; k < m && !found; ++k) {
          const EK::Point_2& s0 = r.polygon[k];
          const EK::Point_2& s1 = r.polygon[(k + 1) % m];
          if (!CGAL::collinear(s0, s1, a) || !CGAL::collinear(s0, s1, b) || !CGAL::collinear(s0, s1, c)) continue;
          if (!CGAL::collinear_are_ordered_along_line(s0, mid, s1)) continue;
          const int outline_segment = r.ccw_segment[k];
          sources[f.idx()].add({region.view, r.stroke, r.outline.source_segment[static_cast<size_t>(outline_segment)]});
          found = true;
        }
        if (found) break;
      }
    }
  }
  return sources;
}

}  // namespace sf::hull
