#include "unfold/lscm.h"

#include "unfold/angles_to_positions.h"
#include "unfold/pattern_figures.h"

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

namespace sf {

std::optional<Eigen::MatrixX2d> cgalLscm(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace SMP = CGAL::Surface_mesh_parameterization;
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex;
  for (Eigen::Index v = 0; v < V.rows(); ++v) vertex.push_back(mesh.add_vertex({V(v, 0), V(v, 1), V(v, 2)}));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    if (mesh.add_face(vertex[static_cast<size_t>(F(f, 0))], vertex[static_cast<size_t>(F(f, 1))],
                      vertex[static_cast<size_t>(F(f, 2))]) == Mesh::null_face())
      return std::nullopt;
  const auto border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  if (border == Mesh::null_halfedge()) return std::nullopt;
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  if (SMP::parameterize(mesh, SMP::LSCM_parameterizer_3<Mesh>(), border, uv) != SMP::OK) return std::nullopt;
  Eigen::MatrixX2d out(V.rows(), 2);
  for (Eigen::Index v = 0; v < V.rows(); ++v) out.row(v) << uv[vertex[static_cast<size_t>(v)]].x(), uv[vertex[static_cast<size_t>(v)]].y();
  if (!out.allFinite()) return std::nullopt;
  // CGAL may return the mirror image; the pattern must face the way the 3D triangles do.
  double area = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) area += signedArea(out, F(f, 0), F(f, 1), F(f, 2));
  if (area < 0) out.col(0) *= -1.0;
  scaleToLengths(V, F, out);
  return out;
}

}  // namespace sf
