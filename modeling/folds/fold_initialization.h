// Fold initialization (paper §5.1-5.2): the draft model is bent along every fold contour.
//
// The triangles on the fold's side of its contour (seen along the stroke's drawing direction,
// the left; docs/format.md) within a region of influence of geodesic radius lambda are rotated about
// their nearest contour segment, by the angle that brings their normal to `fold_angle_deg` with
// the view direction, turning the fold's side toward the viewer (`bulge: out`) or away from it
// (`in`). The angle is scaled by a weight falling from 1 at the contour to 0 at the region's
// border; rotations of overlapping regions are blended as quaternions. One As-2D-as-possible
// deformation with those rotations as targets, features held, bends the mesh.
//
// lambda = Material::foldRegionRadius_mm(). Geodesic distance: Dijkstra along mesh edges from the
// contour.
#pragma once

#include "deform/as_2d_as_possible.h"
#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace sf {

struct FoldTargets {
  std::vector<char> in_fold;                // per face: inside some fold's region of influence (empty: none)
  std::vector<Eigen::Vector3d> normal;      // per face in a fold: the unit normal it should keep
  int fold_faces = 0;
};

// Bends M (world mm) along the folds, face normals updated. `sketch`: the one M's feature tags
// index (its material's fold_angle_deg and thickness set the bend); `constraints`: one per vertex.
// Returns the fold targets the loop keeps (per face of M), or nullopt, M unchanged, with a
// Code::Internal error in `diag` giving the solver's reason, when the deformation system cannot
// be solved.
// Without folds, M is unchanged and no face is in a fold.
std::optional<FoldTargets> initializeFolds(const Sketch& sketch, ModelMesh& M, const std::vector<VertexConstraint>& constraints,
                                           As2DAsPossibleSolver& solver, Diagnostics& diag);

// The rotation turning unit vector a onto unit vector b (identity when parallel; about an axis
// perpendicular to a when opposite).
Eigen::Matrix3d rotationBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace sf
