#include "hull/exact_mesh.h"

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

namespace sf::hull {

namespace PMP = CGAL::Polygon_mesh_processing;

ExactMesh extrudeOutline(const ExactPolygon& polygon, const ViewFrame& frame, double d0, double d1) {
  ExactMesh m;
  const size_t n = polygon.size();
  std::vector<ExactMesh::Vertex_index> lo(n), hi(n);
  for (size_t k = 0; k < n; ++k) {
    lo[k] = m.add_vertex(toWorld(frame, polygon[k], d0));
    hi[k] = m.add_vertex(toWorld(frame, polygon[k], d1));
  }
  for (size_t k = 0; k < n; ++k) {
    const size_t j = (k + 1) % n;
    m.add_face(lo[k], lo[j], hi[j]);
    m.add_face(lo[k], hi[j], hi[k]);
  }
  std::vector<ExactMesh::Vertex_index> cap_lo(lo.rbegin(), lo.rend());
  m.add_face(cap_lo);
  m.add_face(hi);
  PMP::triangulate_faces(m);
  if (!PMP::is_outward_oriented(m)) PMP::reverse_face_orientations(m);
  return m;
}

}  // namespace sf::hull
