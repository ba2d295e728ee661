// Mirror symmetry about the plane x = 0 (`symmetry: x`): a mesh whose vertex i has its mirror
// image at vertex mirror[i] (itself for a vertex on the plane). World mm.
//
// The stages after the tessellation solve symmetric systems, whose solutions are symmetric only to
// rounding, and make choices (which s-edges cover a silhouette) that break ties one way; they
// restore the symmetry after each step, so the model stays symmetric to rounding.
#pragma once

#include "mesh/model_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

inline Eigen::Vector3d reflectedInX(Eigen::Vector3d p) {
  p.x() = -p.x();
  return p;
}

// Each vertex and its mirror image moved to their mean and its reflection (a vertex on the plane
// onto it). `mirror`: empty, or one entry per vertex, an involution (mirror[mirror[i]] == i);
// no change for an empty map. The mesh form updates face normals. Cannot fail.
void symmetrize(std::vector<Eigen::Vector3d>& positions, const std::vector<int>& mirror);
void symmetrize(TriMesh& mesh, const std::vector<int>& mirror);

// The largest distance between a vertex and the reflection of its mirror image (mm; 0 for an
// empty map).
double asymmetry_mm(const TriMesh& mesh, const std::vector<int>& mirror);

}  // namespace sf
