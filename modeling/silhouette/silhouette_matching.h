// Silhouette matching (paper §4.2): the s-edges go back onto their hull positions in their
// view's two coordinates, every feature constraint holds, and every other triangle keeps its
// shape and orientation as well as it can (identity targets of the As-2D-as-possible solver).
#pragma once

#include "deform/as_2d_as_possible.h"
#include "mesh/vertex_constraint.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"

#include <optional>

namespace sf {

// The coordinates the features hold (VertexConstraint; world mm), one entry per constraint.
FixedCoordinates featureCoordinates(const std::vector<VertexConstraint>& constraints);
// Per piece of the system (vertices joined by the triangles the solver uses, usableTriangle),
// each coordinate no vertex of the piece holds is held at the piece's first vertex, where it is
// in `current`, so the solution is unique (the translation gauge; an island or a part hanging on
// slivers would be singular otherwise). `fixed` has one entry per vertex of `current`.
void fixGauge(FixedCoordinates& fixed, const TriMesh& current);

// Adds the s-edge ends: their view's two canvas coordinates at their hull positions H (a
// coordinate a feature already holds keeps the feature's value).
void holdSilhouetteEdges(const std::vector<StrokeSelection>& selection, const TriMesh& H, FixedCoordinates& fixed,
                         const FixedCoordinates& features);

// One matching step: new positions for M's vertices (world mm, same order), or nullopt, with the
// solver's Code::Internal error in `diag`, if the system cannot be solved. M and H have the same
// connectivity; `constraints`: one per vertex.
std::optional<std::vector<Eigen::Vector3d>> matchSilhouettes(As2DAsPossibleSolver& solver, const TriMesh& M,
                                                             const TriMesh& H, const std::vector<StrokeSelection>& selection,
                                                             const std::vector<VertexConstraint>& constraints, Diagnostics& diag);

// After matching, parts of the model may still reach beyond an outline. Each round holds every
// vertex found outside a view's silhouettes where it is projected inside all of them (each view
// moves that view's two coordinates, unless a feature or an s-edge holds them; a coordinate
// already pulled is kept where sliding along the other reaches the outline nearby) with the
// features and s-edges, and solves again with identity targets. A vertex whose pull collapsed a
// triangle (not a sliver, under a thousandth of the median area) is pulled along canvas axes
// only, and if that collapses one too it is left free until a round without collapse has moved
// the others. One still outside then is stuck, and from then on pulled to the nearest point with
// the mesh within twice the pull carried along, then to its hull position H with the mesh around
// it blended toward H, then left free again. Stops when nothing reaches beyond `tolerance_mm`
// (canvas mm) or after `rounds`; a system that cannot be solved ends it early, M as the last
// accepted round left it. Moves M in place (face normals updated); cannot fail, writes no
// diagnostic. Returns the rounds run.
int pullBackProtrusions(As2DAsPossibleSolver& solver, TriMesh& M, const TriMesh& H, const Sketch& sketch,
                        const std::vector<StrokeSelection>& selection, const std::vector<VertexConstraint>& constraints,
                        double tolerance_mm, int rounds);

}  // namespace sf
