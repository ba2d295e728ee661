#include "hull/symmetry_plane.h"

#include <cmath>
#include <vector>

namespace sf::hull {

int sideOfSymmetryPlane(const Eigen::Vector3d& p) {
  if (std::abs(p.x()) <= kOnSymmetryPlane_mm) return 0;
  return p.x() > 0 ? 1 : -1;
}

int sideOfSymmetryPlane(const TriMesh& mesh, TriMesh::FaceHandle f) {
  int side = 0;
  for (auto v : mesh.fv_range(f))
    if (const int s = sideOfSymmetryPlane(toEigen(mesh.point(v))); s != 0) side = s;
  return side;
}

int splitAtSymmetryPlane(ModelMesh& hull) {
  TriMesh& m = hull.mesh;
  for (auto v : m.vertices())
    if (sideOfSymmetryPlane(toEigen(m.point(v))) == 0) m.point(v)[0] = 0;
  // The crossing edges, found first: splitting one leaves the others as they were (its new
  // edges end on the plane, so none of them crosses it).
  std::vector<TriMesh::EdgeHandle> crossing;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const int a = sideOfSymmetryPlane(toEigen(m.point(m.from_vertex_handle(h))));
    const int b = sideOfSymmetryPlane(toEigen(m.point(m.to_vertex_handle(h))));
    if (a * b < 0) crossing.push_back(e);
  }
  for (auto e : crossing) {
    const auto h = m.halfedge_handle(e, 0);
    const Eigen::Vector3d p = toEigen(m.point(m.from_vertex_handle(h))), q = toEigen(m.point(m.to_vertex_handle(h)));
    Eigen::Vector3d at = p + (p.x() / (p.x() - q.x())) * (q - p);
    at.x() = 0;
    // split_copy keeps the faces' provenance on both halves.
    m.split_copy(e, m.add_vertex({at.x(), at.y(), at.z()}));
  }
  m.update_normals();
  return static_cast<int>(crossing.size());
}

}  // namespace sf::hull
