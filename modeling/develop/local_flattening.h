// Fold-preserving developability, second half (paper §5.3, after Wang & Tang 2004): vertices
// whose angle defect is still large move a little along their normal to reduce it.
#pragma once

#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"

#include <vector>

namespace sf {

// One pass over the panel-interior vertices (not on a boundary, seam or border) whose D(V)
// (angle defect in degrees per 1-ring area in m^2, develop/angle_defect.h) exceeds
// `threshold_deg_per_m2`: each moves by delta (world mm) along its normal minimizing
// (2 pi - sum of its corner angles)^2, |delta| within a quarter of its mean edge length, by a few
// secant steps, and only if that lowers its defect. A one-view feature vertex moves along its
// view's depth instead; a fixed vertex does not move, nor does a vertex of a fold triangle
// (`in_fold`, per face; empty for none): a fold's crease is meant to keep its defect.
// `constraints`: one per vertex of `model`. Moves positions in place, face normals not updated;
// cannot fail. Returns the number of vertices moved.
int flattenLocally(ModelMesh& model, const std::vector<VertexConstraint>& constraints, const std::vector<char>& in_fold,
                   double threshold_deg_per_m2);

}  // namespace sf
