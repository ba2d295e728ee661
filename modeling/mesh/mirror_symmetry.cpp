#include "mesh/mirror_symmetry.h"

#include <algorithm>

namespace sf {

void symmetrize(std::vector<Eigen::Vector3d>& positions, const std::vector<int>& mirror) {
  for (size_t i = 0; i < mirror.size(); ++i) {
    const size_t j = static_cast<size_t>(mirror[i]);
    if (j < i) continue;  // done with its image
    if (j == i) {
      positions[i].x() = 0;
      continue;
    }
    const Eigen::Vector3d mean = 0.5 * (positions[i] + reflectedInX(positions[j]));
    positions[i] = mean;
    positions[j] = reflectedInX(mean);
  }
}

void symmetrize(TriMesh& mesh, const std::vector<int>& mirror) {
  if (mirror.empty()) return;
  std::vector<Eigen::Vector3d> p = vertexPositions(mesh);
  symmetrize(p, mirror);
  setVertexPositions(mesh, p);
}

double asymmetry_mm(const TriMesh& mesh, const std::vector<int>& mirror) {
  double worst = 0;
  for (size_t i = 0; i < mirror.size(); ++i) {
    const auto p = toEigen(mesh.point(TriMesh::VertexHandle(static_cast<int>(i))));
    const auto q = toEigen(mesh.point(TriMesh::VertexHandle(mirror[i])));
    worst = std::max(worst, (p - reflectedInX(q)).norm());
  }
  return worst;
}

}  // namespace sf
