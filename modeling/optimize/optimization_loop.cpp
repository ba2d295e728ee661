#include "optimize/optimization_loop.h"

#include "deform/as_2d_as_possible.h"
#include "develop/angle_defect.h"
#include "develop/cone_fitting.h"
#include "develop/local_flattening.h"
#include "diagnostics/expects.h"
#include "mesh/mirror_symmetry.h"
#include "silhouette/constraint_figures.h"
#include "silhouette/silhouette_matching.h"
#include "timing/seconds_since.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace sf {
namespace {

// After the loop, vertices beyond an outline by more than this are pulled back (a margin under
// the report's kProtrusionTolerance_mm).
constexpr double kPullBackTolerance_mm = 0.02;
// Each way of pulling a vertex that turns a triangle over costs a round (four before it is left
// free), and a traced bag's first rounds go to a few dozen such vertices among thousands pulled.
constexpr int kProtrusionRounds = 24;

// Adds the seconds since the last call to `into`.
class StageClock {
 public:
  void lap(double& into) {
    const auto now = std::chrono::steady_clock::now();
    into += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

LoopResult runOptimizationLoop(const Sketch& sketch, const Tessellation& tess, const FoldTargets& folds, ModelMesh& M,
                               const LoopOptions& options, Diagnostics& diag) {
  SF_EXPECTS(M.mesh.n_vertices() == tess.mesh.mesh.n_vertices() && M.mesh.n_faces() == tess.mesh.mesh.n_faces());
  SF_EXPECTS(tess.constraints.size() == M.mesh.n_vertices());
  LoopResult result;
  const TriMesh& H = tess.mesh.mesh;
  // One solver for the developability, matching and pull-back systems: their held sets differ
  // among the same vertices (the s-edges free in one, held in the next), so the symbolic
  // analysis of the first serves them all (as_2d_as_possible.h).
  As2DAsPossibleSolver solver;
  double best_percent = -1;
  // Every iteration's result: the most developable is kept (below).
  struct Iterate {
    double percent;
    std::vector<Eigen::Vector3d> positions;
    std::vector<StrokeSelection> selection;
  };
  std::vector<Iterate> iterates;
  const SilhouetteCandidates silhouette_candidates(sketch, H);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (options.cancelled && options.cancelled()) return result;  // ok stays false; the caller says why
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<Eigen::Vector3d> before = vertexPositions(M.mesh);
    // A system that cannot be factored ends the loop, not the run: the model stays the best
    // iteration so far (or the draft), and the report says so.
    Diagnostics unsolved;  // the solver's reason, reported as the loop's warning
    auto stopHere = [&](const char* system) {
      diag.warning(Code::LoopStopped, std::string("The ") + system + " system could not be solved at iteration " + std::to_string(it + 1) +
                                          "; the model is the best before it. " + firstMessage(unsolved));
      setVertexPositions(M.mesh, before);
    };
    StageClock clock;
    LoopStageTimes& st = result.stages;
    // (a) Developability: every triangle toward its fitted cone, features held.
    FixedCoordinates fixed = featureCoordinates(tess.constraints);
    fixGauge(fixed, M.mesh);
    auto targets = coneFittingTargets(M.mesh);
    for (auto f : M.mesh.faces()) {
      if (folds.in_fold.empty() || !folds.in_fold[f.idx()]) continue;
      const auto n = M.mesh.calc_face_normal(f);
      targets[f.idx()] = rotationBetween(Eigen::Vector3d(n[0], n[1], n[2]).normalized(), folds.normal[f.idx()]);
    }
    clock.lap(st.cone_fitting);
    auto developed = solver.solve(M.mesh, targets, fixed, unsolved);
    clock.lap(st.developability);
    if (!developed) {
      stopHere("developability");
      break;
    }
    setVertexPositions(M.mesh, *developed);
    flattenLocally(M, tess.constraints, folds.in_fold, options.threshold_deg_per_m2);
    symmetrize(M.mesh, tess.mirror);
    clock.lap(st.local_flattening);
    // (b) Silhouettes: select s-edges on H against M, pull them back.
    auto selection = silhouette_candidates.select(vertexPositions(M.mesh));
    addMirrorImages(selection, tess.mirror);
    clock.lap(st.zippering);
    auto matched = matchSilhouettes(solver, M.mesh, H, selection, tess.constraints, unsolved);
    clock.lap(st.matching);
    if (!matched) {
      stopHere("silhouette matching");
      break;
    }
    symmetrize(*matched, tess.mirror);
    setVertexPositions(M.mesh, *matched);
    const double percent = measureDevelopability(M, options.threshold_deg_per_m2).percent_developable;
    clock.lap(st.measuring);
    result.seconds.push_back(secondsSince(t0));
    result.history.push_back(percent);
    result.iterations = it + 1;
    if (options.progress) {
      char line[160];
      std::snprintf(line, sizeof line, "iteration %d: %.2f %% developable (%.3f s)", it + 1, percent, result.seconds.back());
      options.progress(line);
    }
    iterates.push_back({percent, std::move(*matched), std::move(selection)});
    if (percent <= best_percent) break;  // stopped improving: keep the best iteration
    best_percent = percent;
  }
  // The most developable iteration (the earlier of equals) is kept, its vertices beyond an
  // outline pulled back. Where that leaves one beyond the report's tolerance (a small triangle at
  // an s-edge turns over whichever way it is pulled: the doctor bag's tenth iteration), the next
  // most developable one that can be pulled back within it is kept instead; if none can, the best.
  std::stable_sort(iterates.begin(), iterates.end(), [](const Iterate& a, const Iterate& b) { return a.percent > b.percent; });
  auto pullBack = [&](const Iterate& it, ConstraintFigures& figures) {
    setVertexPositions(M.mesh, it.positions);
    const int rounds = pullBackProtrusions(solver, M.mesh, H, sketch, it.selection, tess.constraints, kPullBackTolerance_mm, kProtrusionRounds);
    symmetrize(M.mesh, tess.mirror);
    figures = measureConstraints(sketch, M, it.selection);
    return std::make_pair(rounds, figures.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm);
  };
  if (!iterates.empty()) {
    const auto [best_rounds, best_within] = pullBack(iterates.front(), result.constraints);
    result.selection = iterates.front().selection;
    result.protrusion_rounds = best_rounds;
    if (!best_within) {
      const std::vector<Eigen::Vector3d> best_pulled = vertexPositions(M.mesh);
      bool kept = false;
      for (size_t k = 1; k < iterates.size() && !kept; ++k) {
        ConstraintFigures figures;
        const auto [rounds, within] = pullBack(iterates[k], figures);
        if (!within) continue;
        kept = true;
        result.selection = iterates[k].selection;
        result.protrusion_rounds += rounds;
        result.constraints = figures;
      }
      if (!kept) setVertexPositions(M.mesh, best_pulled);  // none could be: the best, pulled back as far as it goes
    }
  } else {
    result.constraints = measureConstraints(sketch, M, {});
  }
  result.ok = true;
  return result;
}

}  // namespace sf
