// Fold-preserving developability, first half (paper §5.3): per triangle, the cone that best fits
// the normals of its neighbourhood, and the rotation that lays the triangle's normal on it.
//
// N(t) are the triangles sharing a vertex with t, n^ their mean normal. The cone axis A is the
// right singular vector with the smallest singular value of the matrix of rows (n_j - n^)
// (total least squares), oriented so n^.A >= 0, and cos(Theta) = n^.A. The target normal turns
// n_t about n_t x A until its angle to A is Theta (a developable surface's Gauss map is a curve:
// locally, the normals lie on a cone).
#pragma once

#include "mesh/model_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

// One rotation per face, in face order (identity where the face has no area, the neighbourhood
// is flat or n_t is along A): the As-2D targets T^t. Positions in any unit; cannot fail.
std::vector<Eigen::Matrix3d> coneFittingTargets(const TriMesh& mesh);

}  // namespace sf
