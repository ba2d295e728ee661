#include "pipeline/flatten_model.h"

#include "tessellate/tessellation.h"
#include "timing/seconds_since.h"

#include <chrono>
#include <new>

namespace sf {
namespace {

// Panel boundaries and seams held at their positions; every other vertex free.
Tessellation heldBoundaries(const ModelMesh& model) {
  Tessellation t;
  t.mesh = model;
  const TriMesh& m = model.mesh;
  t.constraints.resize(m.n_vertices());
  for (auto v : m.vertices()) {
    t.hull_position.push_back(toEigen(m.point(v)));
    if (isPanelInterior(model, v)) continue;
    VertexConstraint& c = t.constraints[static_cast<size_t>(v.idx())];
    c.kind = VertexConstraint::Kind::Fixed;
    c.target = toEigen(m.point(v));
  }
  return t;
}

// The loop and the polish on the model, kept when they raise percent_developable.
void optimize(const ImportedModel& imported, const FlattenOptions& options, FlattenResult& result) {
  const Tessellation tess = heldBoundaries(result.model);
  ModelMesh optimized = result.model;
  LoopOptions loop;
  loop.max_iterations = options.max_iterations;
  loop.threshold_deg_per_m2 = options.threshold_deg_per_m2;
  loop.progress = options.progress;
  result.loop = runOptimizationLoop(imported.sketch, tess, FoldTargets{}, optimized, loop, result.diag);
  if (!result.loop.ok) return;
  PolishOptions polish;
  polish.threads = options.threads;
  ModelMesh polished = optimized;
  result.polish = polishDevelopability(imported.sketch, polished, tess.constraints, {}, {}, polish);
  double percent = measureDevelopability(optimized, options.threshold_deg_per_m2).percent_developable;
  if (result.polish.ran && !result.polish.folded) {
    const double polished_percent = measureDevelopability(polished, options.threshold_deg_per_m2).percent_developable;
    if (polished_percent > percent) {
      optimized = std::move(polished);
      percent = polished_percent;
      result.polish.kept = true;
    }
  }
  if (percent > result.imported_percent_developable) {
    result.model = std::move(optimized);
    result.optimized = true;
  } else {
    result.diag.warning(Code::LoopStopped, "the optimization did not make the model more developable; the patterns are of the model as imported");
  }
}

}  // namespace

FlattenResult flattenModel(const ImportedModel& imported, const FlattenOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  FlattenResult result;
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  try {
    result.model = imported.model;
    result.imported_percent_developable = measureDevelopability(result.model, options.threshold_deg_per_m2).percent_developable;
    say("import: " + std::to_string(result.model.mesh.n_faces()) + " faces in " + std::to_string(imported.panel_names.size()) + " panel(s), " +
        std::to_string(result.imported_percent_developable) + " % developable");
    if (options.optimize) {
      const auto t1 = std::chrono::steady_clock::now();
      optimize(imported, options, result);
      result.optimize_s = secondsSince(t1);
    }
    result.developability = measureDevelopability(result.model, options.threshold_deg_per_m2);
    if (options.optimize) say("optimize: " + std::to_string(result.developability.percent_developable) + " % developable");
    result.unfolding = unfoldModel(result.model, result.developability.defect_deg_per_m2, &imported.sketch, &imported.panel_names);
    result.diag.append(result.unfolding.diag);
    result.unfold_s = result.unfolding.seconds;
    result.cutting = buildCuttingSheet(result.model, result.unfolding, &imported.sketch, {});  // default allowances, the file's names
    say("unfold: " + std::to_string(result.unfolding.patterns.size()) + " pattern(s), L2 stretch " + std::to_string(result.unfolding.l2_stretch));
    result.ok = true;
  } catch (const std::bad_alloc&) {  // as runPipeline reports it
    result.diag.error(Code::MemoryBudgetExceeded, "Flattening the model ran out of memory and was stopped; simplify the model.");
  } catch (const std::exception& e) {
    result.diag.error(Code::Internal, std::string("Internal failure while flattening: ") + e.what());
  }
  result.total_s = secondsSince(t0);
  return result;
}

}  // namespace sf
