// The sketchfold pipeline as the paper's §3.3 lays it out. The initialization: (1) the visual
// hull of the silhouettes, trimmed by the borders; (2) the feature-aware tessellation; (3) Taubin
// smoothing into the draft model. Then the optimization loop (developability, silhouettes), and
// the unfolding of every panel into its pattern.
#pragma once

#include "cutting/cutting_pattern.h"
#include "diagnostics/diagnostic.h"
#include "develop/angle_defect.h"
#include "develop/developability_polish.h"
#include "hull/visual_hull.h"
#include "optimize/optimization_loop.h"
#include "refine/pattern_refinement.h"
#include "silhouette/constraint_figures.h"
#include "tessellate/tessellation.h"
#include "suggest/cut_suggestion.h"
#include "unfold/unfolding.h"
#include "mesh/model_mesh.h"
#include "sketch/conditioning.h"
#include "sketch/sketch.h"

#include <functional>
#include <string>

namespace sf {

struct PipelineOptions {
  int target_vertices = 0;  // > 0 overrides settings.target_edge_mm (from the tessellation stage on)
  int max_iterations = -1;  // >= 0 overrides settings.max_iterations
  int threads = 2;          // for the stages that run in parallel (the Ceres polish)
  bool polish = false;      // run the Ceres polish after the loop (slow; raises percent_developable, not the patterns)
  int refine_iterations = 0;  // > 0: refine the model toward its patterns, at most this many solves (refine/pattern_refinement.h)
  CuttingOptions cutting;      // notches on the cutting sheet (cutting/cutting_pattern.h)
  bool suggest_seams = false;  // suggest seams and darts for the distorted patterns (suggest/cut_suggestion.h)
  bool initialize_only = false;  // stop after the draft model (benchmarks of the initialization)
  std::function<void(const std::string&)> progress;  // one line per stage; may be empty
  std::function<bool()> cancelled;  // polled between stages and iterations; true stops the run (Code::Cancelled)
  double time_budget_s = 0;         // > 0: a run still going after this long stops (Code::TimeBudgetExceeded)
  double memory_budget_mb = 0;      // > 0: a run whose process holds more memory (resident, MB) stops
                                    // (Code::MemoryBudgetExceeded); checked where the time budget is
};

struct StageTimes {
  double hull_s = 0;        // visual hull and trimming
  double tessellate_s = 0;  // feature curves and tessellation
  double smooth_s = 0;      // Taubin smoothing
  double initialize_s = 0;  // the whole initialization stage
  std::vector<double> per_iteration_s;  // the optimization loop
  double polish_s = 0;
  double refine_s = 0;      // the refinement toward the patterns, its unfoldings included
  double unfold_s = 0;      // cutting, flattening, measuring and laying out the patterns
  double suggest_s = 0;     // the seam suggestions (each tried cut unfolds the model again)
  double total_s = 0;
};

struct PipelineResult {
  bool ok = false;  // a model was made; a panel that could not be unfolded, or a bad `pieces` entry, is still an error in diag
  Diagnostics diag;
  ConditioningReport conditioning;  // what input conditioning changed in the drawn strokes
  Sketch sketch;  // the sketch as modelled (conditioned; with `symmetry: x`, its mirror images too):
                  // the one the model's stroke references (FeatureTag, PatternLine) index
  ModelMesh model;  // the current model M (world mm): the draft model after initialization
  HullStats hull;
  Tessellation tessellation;  // H, the per-vertex constraints and the features as laid
  double target_edge_mm = 0;  // the edge length used
  DevelopabilityFigures developability;  // of `model`
  double draft_percent_developable = 0;
  FoldTargets folds;
  LoopResult loop;
  double loop_percent_developable = 0;    // before the polish
  PolishResult polish;
  RefinementResult refinement;            // with PipelineOptions::refine_iterations
  ConstraintFigures constraints;          // of `model`
  UnfoldResult unfolding;                 // the patterns of `model`
  CuttingSheet cutting;                   // the patterns as cut: allowances, notches, labels
  CutSuggestions suggestions;             // with PipelineOptions::suggest_seams: the cuts and the pieces they give
  StageTimes times;
};

// Conditions the sketch (its repeated points dropped: withoutRepeatedPoints; traced strokes
// smoothed, nearly agreeing views made to agree: conditionSketch), validates it, then runs every
// stage. Never throws: failures become diag errors (std::bad_alloc: MemoryBudgetExceeded; any
// other exception: Internal).
PipelineResult runPipeline(const Sketch& sketch, const PipelineOptions& options);

}  // namespace sf
