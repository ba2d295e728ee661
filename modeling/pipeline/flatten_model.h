// Flattening a 3D model the designer already has (sketchfold-cli flatten, File > Import model):
// the imported panels, optionally made more developable, unfolded into the same patterns,
// error map and figures as a sketched model. No silhouettes: the optimization runs the paper's
// developability step (cone fitting, As-2D deformation, local flattening) and the Ceres polish
// with every vertex on a panel boundary or seam held where the file put it, so the seams keep
// their 3D curves and lengths. World mm.
#pragma once

#include "cutting/cutting_pattern.h"
#include "develop/angle_defect.h"
#include "develop/developability_polish.h"
#include "diagnostics/diagnostic.h"
#include "import/mesh_repair.h"
#include "optimize/optimization_loop.h"
#include "unfold/unfolding.h"

#include <functional>
#include <string>

namespace sf {

struct FlattenOptions {
  bool optimize = false;  // run the loop and the Ceres polish (the polish has its own 120 s budget)
  double threshold_deg_per_m2 = kDefaultDevelopableThreshold_deg_per_m2;
  int max_iterations = 10;
  int threads = 2;
  std::function<void(const std::string&)> progress;  // one line per stage; may be empty
};

struct FlattenResult {
  bool ok = false;     // a model and its patterns (some panels may still be errors in diag)
  Diagnostics diag;
  ModelMesh model;     // the imported model, or the optimized one when that was kept
  DevelopabilityFigures developability;  // of `model`
  double imported_percent_developable = 0;  // percent (0-100) of the imported model
  bool optimized = false;                // --optimize ran and its model was kept
  LoopResult loop;
  PolishResult polish;
  UnfoldResult unfolding;
  CuttingSheet cutting;  // the patterns as cut (cutting/cutting_pattern.h)
  double optimize_s = 0, unfold_s = 0, total_s = 0;  // seconds
};

// `imported`: repairMesh's result. Never throws: std::bad_alloc inside becomes a
// Code::MemoryBudgetExceeded error, any other exception a Code::Internal one, with ok = false. An optimization that does not raise
// percent_developable is dropped with a Code::LoopStopped warning (the patterns are then of the
// model as imported); unfolding errors and warnings are appended to diag with ok still true.
FlattenResult flattenModel(const ImportedModel& imported, const FlattenOptions& options);

}  // namespace sf
