// Stage 3 (paper §3.3, step 2): the optimization loop. While developability improves (and at
// most max_iterations times): (a) optimize developability (cone fitting + one deformation, then
// local flattening), (b) select the silhouette edges by zippering and match the silhouettes.
// Every iteration ends with all constraints met; the best iteration is kept, its vertices beyond
// an outline pulled back onto it (or, if that leaves one more than kProtrusionTolerance_mm out,
// the most developable iteration for which it does not; if none, the best as far as it pulls).
#pragma once

#include "diagnostics/diagnostic.h"
#include "folds/fold_initialization.h"
#include "mesh/model_mesh.h"
#include "silhouette/constraint_figures.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"
#include "tessellate/tessellation.h"

#include <functional>
#include <string>
#include <vector>

namespace sf {

struct LoopOptions {
  int max_iterations = 10;
  double threshold_deg_per_m2 = kDefaultDevelopableThreshold_deg_per_m2;
  std::function<void(const std::string&)> progress;
  std::function<bool()> cancelled;  // polled before each iteration; true ends the loop with ok = false and no diagnostic
};

// Where an iteration's time goes, summed over the iterations (seconds).
struct LoopStageTimes {
  double cone_fitting = 0;     // per-triangle cone fits and fold targets
  double developability = 0;   // the As-2D solve toward them
  double local_flattening = 0; // Wang & Tang's pass
  double zippering = 0;        // s-edge selection
  double matching = 0;         // silhouette matching solve
  double measuring = 0;        // percent_developable of the iteration
};

struct LoopResult {
  bool ok = false;
  int iterations = 0;                     // iterations run
  std::vector<double> history;            // percent_developable after each iteration
  std::vector<double> seconds;            // time of each iteration
  LoopStageTimes stages;
  std::vector<StrokeSelection> selection; // the s-edges of the kept iteration
  int protrusion_rounds = 0;              // pull-back rounds after the loop
  ConstraintFigures constraints;          // measured on M as it ends
};

// M starts as the draft model and ends as the kept iteration's mesh (world mm). Fold triangles
// keep their fold normals as targets in the developability step (§5.3). Requires M with the
// connectivity of tess.mesh (H), `sketch` the one its tags index, `folds` from initializeFolds
// (or empty). A system that cannot be solved ends the loop, not the run: a Code::LoopStopped
// warning, and the model is the best iteration before it (the draft if none). ok is false only
// when options.cancelled stopped it, with no diagnostic and M as the last iteration left it.
LoopResult runOptimizationLoop(const Sketch& sketch, const Tessellation& tess, const FoldTargets& folds, ModelMesh& M,
                               const LoopOptions& options, Diagnostics& diag);

}  // namespace sf
