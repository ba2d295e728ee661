// Beyond the paper, on request: the model refined toward its own patterns (a local-global
// projection, as-rigid-as-possible with the flat pieces as the rest shape).
//
// Local step: every model triangle's pattern triangle is turned (a proper rotation, the
// pattern's up onto the triangle's normal) to fit the triangle where it is now. Global step: one
// As-2D-as-possible solve (deform/as_2d_as_possible.h) with those frames as targets, so every
// triangle takes its pattern triangle's shape as well as the others let it. Held through it: the
// feature constraints, the s-edges on their strokes and every vertex on a panel's boundary
// (seams and borders keep their 3D lengths, so a panel's refinement does not push distortion into
// its neighbour). After the solve the model is pulled back inside its outlines
// (pullBackProtrusions, which may slide a boundary vertex along its stroke) and unfolded again.
// Iterations stop when the mean edge-length error (area weighted over the panels) stops falling
// by a thousandth of itself, or is under 1e-4; the best is kept.
//
// What it buys and costs is measured in the README: the patterns' edge p95 falls, but the model's
// interior tightens (its area shrinks by a few percent where the drawn shape is doubly curved),
// and every iteration costs an unfolding, so it is not on the default path. World mm.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"
#include "tessellate/tessellation.h"
#include "unfold/unfolding.h"

#include <functional>
#include <vector>

namespace sf {

// The iterations the CLI's --refine allows (they stop earlier once the error stops falling).
constexpr int kRefineIterations = 20;

struct RefinementResult {
  int iterations = 0;             // solves run
  int kept_iteration = 0;         // 0: the model as it came (nothing improved)
  // Before, then after each iteration: the patterns' mean |2D / 3D edge length - 1| (a fraction),
  // area weighted over the panels.
  std::vector<double> mean_edge_error;
  double seconds = 0;  // wall clock, its unfoldings included
};

// model: the loop's result (world mm), refined in place; unfolding: its patterns, replaced by
// those of the refined model. tess: H and the constraints; selection: the loop's s-edges;
// unfold: the pipeline's unfolding of a model (unfoldModel with its names). At most
// `iterations` solves. model must have tess.mesh's connectivity. Cannot fail and writes no
// diagnostic: a solve that cannot be factored ends the iterations, and model and unfolding are
// left at the best iteration (as they came when none improved).
RefinementResult refineTowardPatterns(const Sketch& sketch, const Tessellation& tess, const std::vector<StrokeSelection>& selection,
                                      const std::function<UnfoldResult(const ModelMesh&)>& unfold, int iterations, ModelMesh& model,
                                      UnfoldResult& unfolding);

}  // namespace sf
