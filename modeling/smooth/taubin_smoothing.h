// Taubin's lambda/mu smoothing (Taubin 1995) of the tessellated hull into the draft model (§3.3),
// with the feature constraints held: a one-view feature vertex slides only along its view's depth
// line, a two-view feature vertex (and every constrained boundary vertex) stays where it is.
#pragma once

#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"

#include <vector>

namespace sf {

struct TaubinOptions {
  int iterations = 200;  // lambda/mu pairs
  double lambda = 0.5;
  double mu = -0.53;
};

// Moves `mesh`'s vertices in place (world mm), each put on its constraint first; face normals
// updated. `constraints` has one entry per vertex. Cannot fail.
void taubinSmooth(TriMesh& mesh, const std::vector<VertexConstraint>& constraints, const TaubinOptions& options = {});

// Puts a vertex back on its constraint (Fixed: the target; SlideAlongDepth: the target's canvas
// coordinates in that view, depth kept; Free: p as it is). World mm.
Eigen::Vector3d applyConstraint(const VertexConstraint& c, const Eigen::Vector3d& p);

}  // namespace sf
