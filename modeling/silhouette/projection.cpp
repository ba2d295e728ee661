#include "silhouette/projection.h"

#include "sketch/view_frame.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>

namespace sf {
namespace {
using EK = CGAL::Exact_predicates_exact_constructions_kernel;
}

double projectedArea(const TriMesh& mesh, View view) {
  const ViewFrame frame = ViewFrame::of(view);
  std::vector<CGAL::Polygon_2<EK>> triangles;
  for (auto f : mesh.faces()) {
    std::vector<EK::Point_2> p;
    for (auto v : mesh.fv_range(f)) {
      const auto& q = mesh.point(v);
      p.emplace_back(q[frame.u_axis], q[frame.v_axis]);
    }
    const auto o = CGAL::orientation(p[0], p[1], p[2]);
    if (o == CGAL::COLLINEAR) continue;  // seen edge-on: covers no area
    if (o == CGAL::CLOCKWISE) std::swap(p[1], p[2]);
    triangles.emplace_back(p.begin(), p.end());
  }
  CGAL::Polygon_set_2<EK> set;
  set.join(triangles.begin(), triangles.end());
  std::vector<CGAL::Polygon_with_holes_2<EK>> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  EK::FT area = 0;
  for (const auto& part : parts) {
    area += part.outer_boundary().area();
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) area += h->area();  // holes are clockwise
  }
  return CGAL::to_double(area);
}

}  // namespace sf
