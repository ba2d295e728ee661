// Beyond the paper: a nonlinear polish of developability with Ceres after the loop.
//
// Minimizes, over the vertex positions, the angle defects (2 pi - corner angle sum, radians) of
// the panel-interior vertices under a Cauchy loss whose scale falls over the first rounds (a
// vertex that cannot be made developable keeps its defect rather than smearing it over its
// neighbours), plus a weak regularizer keeping each vertex near where the loop left it, a
// penalty on triangles losing more than half their area (defects alone do not see a triangle
// turn over) and one on vertices reaching beyond a silhouette. Every hard constraint holds
// exactly through a Ceres manifold per vertex: the affine subspace left free by its constraint
// planes (polish_constraints.h): a fixed vertex is constant, a one-view feature vertex moves
// along its depth only, an s-edge end slides along its stroke segment. The problem is
// underdetermined (one defect per vertex, up to three unknowns), so Levenberg-Marquardt runs
// with identity damping, each vertex's motion measured in units of its smallest triangle
// altitude: its steps are damped minimum-norm Gauss-Newton steps, which move the mesh as little
// as a step needs and small triangles in proportion. Fold triangles keep their fold normals
// within a few degrees (a penalty beyond them), so a fold's crease can become developable as a
// folded sheet is, without losing its angle. After each solve the active set adds what planes
// cannot say (segment ends, outlines) and the solve is repeated. World mm.
#pragma once

#include "folds/fold_initialization.h"
#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"

#include <vector>

namespace sf {

struct PolishOptions {
  int threads = 2;
  double time_budget_s = 120;  // a safety net: the iterations are bounded (see the .cpp)
  // How far the projection may reach beyond a silhouette: the penalty starts at the leeway, the
  // active set pulls back past the tolerance; both under the report's 0.05 mm.
  double protrusion_leeway_mm = 0.04;
  double protrusion_tolerance_mm = 0.045;
};

struct PolishResult {
  bool ran = false;
  int iterations = 0;  // Levenberg-Marquardt iterations, all rounds
  int rounds = 0;      // solves (the active set grew between them)
  int activated = 0;   // vertices the active set brought back
  int held = 0;        // vertices held after a round turned their triangles over (it was run again)
  // Ceres' cost, 1/2 sum of squared residuals under the loss: defects in radians, the penalties
  // and the regularizer included.
  double initial_cost = 0, final_cost = 0;
  bool folded = false;  // a triangle turned over: the polish was discarded (model as it came)
  bool kept = false;    // set by the pipeline: the polished mesh became the model
};

// Polishes `model` (world mm) in place, face normals updated. `sketch`: the one the model's
// stroke references index; `constraints`: one per vertex; `selection`: the loop's s-edges (vertex
// ids of the model); `folds`: the fold triangles and their normals (empty for none); the
// threshold is sketch.settings.developable_threshold_deg_per_m2. Cannot fail or throw: with no
// panel-interior vertex it does nothing (ran = false); a round that turns a triangle over is
// undone and run again with its vertices held (a few times), and if the end result still has
// one turned over, the model is put back as it came (folded = true). New rounds stop once
// options.time_budget_s has passed.
PolishResult polishDevelopability(const Sketch& sketch, ModelMesh& model, const std::vector<VertexConstraint>& constraints,
                                  const std::vector<StrokeSelection>& selection, const FoldTargets& folds,
                                  const PolishOptions& options);

}  // namespace sf
