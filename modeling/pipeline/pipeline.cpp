#include "pipeline/pipeline.h"

#include "cutting/piece_names.h"
#include "develop/hold_on_hull.h"
#include "hull/symmetry_plane.h"
#include "mesh/mirror_symmetry.h"
#include "pipeline/memory_use.h"
#include "smooth/taubin_smoothing.h"
#include "sketch/conditioning.h"
#include "sketch/validate_sketch.h"
#include "timing/seconds_since.h"

#include <cmath>
#include <optional>

#include <algorithm>
#include <chrono>
#include <new>
#include <exception>

namespace sf {
namespace {

// Tessellates at settings.target_edge_mm, or, for options.target_vertices = N, at the edge length that
// lands near N vertices: a first guess from the hull's area (equilateral triangles), then secant
// steps on log(count) against log(edge), since the rims' fixed vertices make the count fall
// slower than 1/edge^2. Keeps the closest of at most five tries.
std::optional<Tessellation> tessellate(const Sketch& sketch, const ModelMesh& hull, const PipelineOptions& options,
                                       PipelineResult& result, Diagnostics& diag) {
  if (options.target_vertices <= 0) {
    result.target_edge_mm = sketch.settings.target_edge_mm;
    return tessellateHull(sketch, hull, result.target_edge_mm, diag);
  }
  const double goal = options.target_vertices;
  double h = std::sqrt(2.0 * surfaceArea(hull.mesh) / (std::sqrt(3.0) * goal));
  double slope = -2;  // d log(count) / d log(h) for a uniform mesh
  std::optional<Tessellation> best;
  double best_error = 1e300, prev_log_h = 0, prev_log_n = 0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    auto tess = tessellateHull(sketch, hull, h, diag);
    if (!tess) return tess;
    const double n = static_cast<double>(tess->mesh.mesh.n_vertices());
    const double error = std::abs(std::log(n / goal));
    if (error < best_error) best_error = error, best = std::move(tess), result.target_edge_mm = h;
    if (error < 0.03) break;
    if (attempt > 0 && std::log(h) != prev_log_h) slope = std::min(-0.2, (std::log(n) - prev_log_n) / (std::log(h) - prev_log_h));
    prev_log_h = std::log(h);
    prev_log_n = std::log(n);
    h = std::exp(prev_log_h + (std::log(goal) - prev_log_n) / slope);
  }
  return best;
}

// A symmetric design's hull is split along x = 0 and its x >= 0 half meshed and mirrored
// (hull/symmetry_plane.h, tessellate/mirror_halves.h). Where the split hull cannot be meshed, the
// whole one is, as an asymmetric design's would be (its features are mirrored all the same), and
// a warning says that the model is not exactly symmetric.
std::optional<Tessellation> tessellateModel(const Sketch& sketch, const ModelMesh& hull, const PipelineOptions& options,
                                            PipelineResult& result) {
  if (sketch.symmetry != Symmetry::X) return tessellate(sketch, hull, options, result, result.diag);
  ModelMesh split = hull;
  hull::splitAtSymmetryPlane(split);
  Diagnostics attempt;
  if (auto tess = tessellate(sketch, split, options, result, attempt)) {
    result.diag.append(attempt);
    return tess;
  }
  result.diag.warning(Code::NotSymmetric, "The model is not exactly symmetric: its halves could not be meshed apart (" +
                                              (attempt.ok() ? std::string("no reason given") : firstMessage(attempt)) +
                                              "), so it is meshed whole.");
  Sketch whole = sketch;
  whole.symmetry = Symmetry::None;
  return tessellate(whole, hull, options, result, result.diag);
}

}  // namespace

PipelineResult runPipeline(const Sketch& drawn, const PipelineOptions& options) {
  PipelineResult result;
  const Sketch& sketch = result.sketch;  // the sketch as modelled, conditioned below
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  // Between stages and iterations: a cancelled run, or one over its time or memory budget, ends
  // with an error and no result (the same mechanism).
  auto over_budget = [&] { return options.time_budget_s > 0 && secondsSince(t0) > options.time_budget_s; };
  auto over_memory = [&] { return options.memory_budget_mb > 0 && residentMegabytes() > options.memory_budget_mb; };
  auto halted = [&] { return over_budget() || over_memory() || (options.cancelled && options.cancelled()); };
  const std::string memory_advice = "; raise the memory budget or target_edge_mm.";
  auto stopped = [&] {
    if (!halted()) return false;
    if (over_budget())
      result.diag.error(Code::TimeBudgetExceeded, "The run took longer than its budget of " + std::to_string(options.time_budget_s) +
                                                      " s and was stopped; raise the time budget or target_edge_mm.");
    else if (over_memory())
      result.diag.error(Code::MemoryBudgetExceeded, "The run held " + std::to_string(static_cast<long>(residentMegabytes())) +
                                                        " MB, more than its budget of " +
                                                        std::to_string(static_cast<long>(options.memory_budget_mb)) +
                                                        " MB, and was stopped" + memory_advice);
    else
      result.diag.error(Code::Cancelled, "The run was cancelled.");
    return true;
  };
  try {
    result.sketch = conditionSketch(withoutRepeatedPoints(drawn), result.conditioning, result.diag);
    if (!validateSketch(sketch, result.diag)) return result;
    say("initialize: visual hull");
    const auto th = std::chrono::steady_clock::now();
    HullResult hull = buildVisualHull(sketch, HullOptions{}, result.diag);
    result.times.hull_s = secondsSince(th);
    if (!hull.ok || stopped()) return result;
    result.hull = hull.stats;
    say("initialize: hull " + std::to_string(hull.stats.hull_faces) + " faces, " +
        std::to_string(hull.stats.removed_faces) + " trimmed by borders, " + std::to_string(hull.stats.cut_edges) +
        " edges cut open, " +
        std::to_string(hull.stats.removed_vertices) + " pass-through vertices removed");

    const auto tt = std::chrono::steady_clock::now();
    auto tess = tessellateModel(sketch, hull.mesh, options, result);
    result.times.tessellate_s = secondsSince(tt);
    if (!tess || stopped()) return result;
    say("initialize: tessellation " + std::to_string(tess->mesh.mesh.n_vertices()) + " vertices at " +
        std::to_string(result.target_edge_mm) + " mm, " + std::to_string(tess->stats.sheets) + " sheets, " +
        std::to_string(tess->stats.feature_runs) + " feature curves");

    const auto ts = std::chrono::steady_clock::now();
    holdDevelopablePanelsOnHull(tess->mesh, tess->constraints);
    result.model = tess->mesh;
    taubinSmooth(result.model.mesh, tess->constraints);
    symmetrize(result.model.mesh, tess->mirror);
    result.times.smooth_s = secondsSince(ts);
    result.tessellation = std::move(*tess);
    const double threshold = sketch.settings.developable_threshold_deg_per_m2;
    As2DAsPossibleSolver fold_solver;
    auto folds = initializeFolds(sketch, result.model, result.tessellation.constraints, fold_solver, result.diag);
    if (!folds) return result;
    result.folds = std::move(*folds);
    symmetrize(result.model.mesh, result.tessellation.mirror);
    if (result.folds.fold_faces > 0) say("initialize: folds bend " + std::to_string(result.folds.fold_faces) + " triangles");
    result.developability = measureDevelopability(result.model, threshold);
    result.draft_percent_developable = result.developability.percent_developable;
    say("initialize: draft model smoothed, " + std::to_string(result.draft_percent_developable) + " % developable");
    result.times.initialize_s = secondsSince(t0);
    if (options.initialize_only) {
      result.ok = true;
      result.times.total_s = secondsSince(t0);
      return result;
    }

    LoopOptions loop;
    loop.max_iterations = options.max_iterations >= 0 ? options.max_iterations : sketch.settings.max_iterations;
    loop.threshold_deg_per_m2 = threshold;
    loop.progress = options.progress;
    loop.cancelled = halted;
    result.loop = runOptimizationLoop(sketch, result.tessellation, result.folds, result.model, loop, result.diag);
    if (!result.loop.ok) {
      stopped();  // cancelled or over its budget: says which (other failures have their own error)
      return result;
    }
    if (stopped()) return result;
    result.times.per_iteration_s = result.loop.seconds;
    result.developability = measureDevelopability(result.model, threshold);
    result.loop_percent_developable = result.developability.percent_developable;
    result.constraints = result.loop.constraints;

    // The Ceres polish, on request; kept only if it raises the share of developable vertices
    // and leaves the silhouettes as matched as the loop did.
    if (options.polish) {
      const auto tp = std::chrono::steady_clock::now();
      ModelMesh polished = result.model;
      PolishOptions polish;
      polish.threads = options.threads;
      if (options.time_budget_s > 0)  // the polish ends within what is left of the run's budget
        polish.time_budget_s = std::min(polish.time_budget_s, std::max(0.0, options.time_budget_s - secondsSince(t0)));
      result.polish = polishDevelopability(sketch, polished, result.tessellation.constraints, result.loop.selection, result.folds, polish);
      if (result.polish.ran && !result.polish.folded) {
        symmetrize(polished.mesh, result.tessellation.mirror);
        const DevelopabilityFigures developability = measureDevelopability(polished, threshold);
        const ConstraintFigures constraints = measureConstraints(sketch, polished, result.loop.selection);
        if (developability.percent_developable > result.loop_percent_developable && !worseConstraints(constraints, result.constraints)) {
          result.model = std::move(polished);
          result.polish.kept = true;
          result.developability = developability;
          result.constraints = constraints;
        }
      }
      result.times.polish_s = secondsSince(tp);
    }
    // Stage 4: the patterns. A panel that cannot be flattened is an error of the sketch (it
    // needs a seam), but the model and the other patterns are still results.
    std::vector<PieceName> names = namePanels(result.model, sketch, result.diag);
    pairMirrorImages(result.model, sketch, names);
    const std::vector<std::string> panel_names = panelNames(names);
    auto unfold = [&](const ModelMesh& model) { return unfoldModel(model, result.developability.defect_deg_per_m2, &sketch, &panel_names); };
    result.unfolding = unfold(result.model);
    if (options.refine_iterations > 0) {
      result.refinement = refineTowardPatterns(sketch, result.tessellation, result.loop.selection, unfold, options.refine_iterations,
                                               result.model, result.unfolding);
      result.times.refine_s = result.refinement.seconds;
      result.developability = measureDevelopability(result.model, threshold);
      result.constraints = measureConstraints(sketch, result.model, result.loop.selection);
      say("refine: " + std::to_string(result.refinement.iterations) + " iteration(s), mean edge error " +
          std::to_string(result.refinement.mean_edge_error.front()) + " -> " + std::to_string(result.refinement.mean_edge_error[static_cast<size_t>(result.refinement.kept_iteration)]));
    }
    // The report's figures are those measured on the final mesh (above).
    warnUnmetConstraints(result.constraints, result.diag);
    result.diag.append(result.unfolding.diag);
    result.cutting = buildCuttingSheet(result.model, result.unfolding, &sketch, names, options.cutting);
    result.times.unfold_s = result.unfolding.seconds;
    if (options.suggest_seams) {
      result.suggestions = suggestCuts(result.model, result.unfolding, sketch, result.developability.defect_deg_per_m2);
      result.times.suggest_s = result.suggestions.seconds;
      if (!result.suggestions.cuts.empty())
        say("suggest: " + std::to_string(result.suggestions.cuts.size()) + " seam(s) and dart(s), worst area error " +
            std::to_string(result.unfolding.worst_area_error) + " -> " + std::to_string(result.suggestions.pieces.worst_area_error));
    }
    if (options.progress)
      options.progress("unfold: " + std::to_string(result.unfolding.patterns.size()) + " pattern(s), L2 stretch " +
                       std::to_string(result.unfolding.l2_stretch));
    result.ok = true;
  } catch (const std::bad_alloc&) {
    result.diag.error(Code::MemoryBudgetExceeded,
                      (options.memory_budget_mb > 0 ? "The run needed more than its memory budget of " +
                                                          std::to_string(static_cast<long>(options.memory_budget_mb)) + " MB"
                                                    : std::string("The run ran out of memory")) +
                          " and was stopped" + memory_advice);
  } catch (const std::exception& e) {
    result.diag.error(Code::Internal, std::string("Internal failure while modeling: ") + e.what());
  }
  result.times.total_s = secondsSince(t0);
  return result;
}

}  // namespace sf
