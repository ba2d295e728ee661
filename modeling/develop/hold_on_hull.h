// Panels the visual hull already makes developable keep its shape (after "Turn 3" of the
// algorithm notes: every face of the hull lies on one view's extrusion, a general cylinder).
//
// A panel lying on one extrusion (all its faces on walls of one view's one silhouette: a gusset,
// an end panel, a round end cut out by seams along an outline) unrolls with no distortion. So
// does a net of such walls joined along straight creases (a box's body cut open down one side):
// what curvature the hull has sits at its vertices, and such a panel has none. Smoothing and the
// loop can only take these panels away from the exact surface, so their vertices are held on the
// hull: a vertex on one extrusion slides only along that view's depth, one where two extrusions
// meet (a crease) stays put. A panel with a fold is left free: the fold bends it off the hull.
#pragma once

#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"

#include <vector>

namespace sf {

// A panel of several extrusions counts as developable on the hull below this total |angle
// defect| of its interior vertices (degrees): half the 7 degrees a 2 % edge tolerance leaves a
// piece (a cone of defect d strains a piece's outline by about d / 360), so that its pattern is
// within tolerance as the hull has it. The loop does not remove curvature, and left to it such a
// panel comes out worse (a traced box's body with 2 degrees: 2.3 % larger).
inline constexpr double kDevelopableOnHull_deg = 3.5;

// `hull`: the tessellated hull with panels labelled and each face's hull source (its wall);
// `constraints`: per vertex, tightened for the vertices of panels the hull makes developable.
// Returns how many panels are held.
int holdDevelopablePanelsOnHull(const ModelMesh& hull, std::vector<VertexConstraint>& constraints);

}  // namespace sf
