// Beyond the paper: a nonlinear polish of developability with Ceres after the loop.
//
// Minimizes, over the vertex positions, the angle defects (2 pi - corner angle sum, radians) of
// the panel-interior vertices plus a small regularizer keeping each vertex near where the loop
// left it. Hard constraints hold exactly through Ceres manifolds: a fixed vertex is constant, a
// one-view feature vertex keeps its view's two canvas coordinates (only its depth is free), an
// s-edge vertex keeps its view's two coordinates. World mm.
#pragma once

#include "mesh/model_mesh.h"
#include "silhouette/zippering.h"
#include "tessellate/tessellation.h"

#include <vector>

namespace sf {

struct PolishResult {
  bool ran = false;
  int iterations = 0;          // Levenberg-Marquardt iterations
  double initial_cost = 0, final_cost = 0;
};

PolishResult polishDevelopability(ModelMesh& model, const std::vector<VertexConstraint>& constraints,
                                  const std::vector<StrokeSelection>& selection, int threads);

}  // namespace sf
