#include "hull/hull_provenance.h"

#include <Eigen/Geometry>

namespace sf::hull {

// Tested on the rounded coordinates, with a tolerance far below any drawn detail and far above
// the rounding of exact intersection points: asking the exact kernel whether a face normal's
// component is exactly zero forces the exact evaluation of every constructed point (it doubled
// the hull's cost).
std::vector<HullSource> tagHullSources(const ExactMesh& mesh, const std::array<ViewRegion, 3>& regions) {
  std::vector<HullSource> sources(mesh.number_of_faces() + mesh.number_of_removed_faces());
  double scale = 1;
  for (auto v : mesh.vertices())
    scale = std::max(scale, rounded(mesh.point(v)).cwiseAbs().maxCoeff());
  const double tol = 1e-9 * scale;
  for (auto f : mesh.faces()) {
    const auto p = roundedCorners(mesh, f);
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (n.norm() == 0) continue;
    for (const ViewRegion& region : regions) {
      if (region.empty()) continue;
      const ViewFrame frame = ViewFrame::of(region.view);
      if (std::abs(n[frame.depth_axis]) > 1e-9 * n.norm()) continue;  // not parallel to this view's line of sight
      std::array<Eigen::Vector2d, 3> c;
      for (int k = 0; k < 3; ++k) c[static_cast<size_t>(k)] = frame.toCanvas(p[static_cast<size_t>(k)]);
      const Eigen::Vector2d mid = (c[0] + c[1] + c[2]) / 3;
      bool found = false;
      for (const RegionOutline& r : region.outlines) {
        const int m = r.outline.size();
        for (int k = 0; k < m && !found; ++k) {
          const Eigen::Vector2d a = r.outline.point(k), b = r.outline.next(k);
          const double len = (b - a).norm();
          const Eigen::Vector2d dir = (b - a) / len, normal(-dir.y(), dir.x());
          bool on_line = true;
          for (const auto& q : c) on_line = on_line && std::abs((q - a).dot(normal)) <= tol;
          const double t = (mid - a).dot(dir);
          if (!on_line || t < -tol || t > len + tol) continue;
          sources[f.idx()].add({region.view, r.stroke, r.outline.source_segment[static_cast<size_t>(k)]});
          found = true;
        }
        if (found) break;
      }
    }
  }
  // Slivers whose rounded corners are collinear (or whose normal is noise) match no wall: they
  // lie on the wall of a neighbour, so they take a neighbour's source.
  for (bool changed = true; changed;) {
    changed = false;
    for (auto f : mesh.faces()) {
      if (sources[f.idx()].count > 0) continue;
      for (auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const auto g = mesh.face(mesh.opposite(h));
        if (g == ExactMesh::null_face() || sources[g.idx()].count == 0) continue;
        sources[f.idx()] = sources[g.idx()];
        changed = true;
        break;
      }
    }
  }
  return sources;
}

}  // namespace sf::hull
