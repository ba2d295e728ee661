#include "pipeline/pipeline.h"

#include "smooth/taubin_smoothing.h"
#include "sketch/validate_sketch.h"

#include <cmath>
#include <optional>

#include <chrono>
#include <exception>

namespace sf {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Tessellates at settings.target_edge_mm, or, for --target-vertices N, at the edge length that
// lands near N vertices: a first guess from the hull's area (equilateral triangles), then one
// correction from the count obtained.
std::optional<Tessellation> tessellate(const Sketch& sketch, const ModelMesh& hull, const PipelineOptions& options,
                                       PipelineResult& result) {
  double h = sketch.settings.target_edge_mm;
  if (options.target_vertices > 0) h = std::sqrt(2.0 * surfaceArea(hull.mesh) / (std::sqrt(3.0) * options.target_vertices));
  for (int attempt = 0;; ++attempt) {
    result.target_edge_mm = h;
    auto tess = tessellateHull(sketch, hull, h, result.diag);
    if (!tess || options.target_vertices <= 0 || attempt == 1) return tess;
    const double ratio = static_cast<double>(tess->mesh.mesh.n_vertices()) / options.target_vertices;
    if (std::abs(ratio - 1) < 0.05) return tess;
    h *= std::sqrt(ratio);
  }
}

}  // namespace

PipelineResult runPipeline(const Sketch& sketch, const PipelineOptions& options) {
  PipelineResult result;
  const auto t0 = std::chrono::steady_clock::now();
  auto say = [&](const std::string& line) {
    if (options.progress) options.progress(line);
  };
  if (!validateSketch(sketch, result.diag)) return result;
  try {
    say("initialize: visual hull");
    const auto th = std::chrono::steady_clock::now();
    HullResult hull = buildVisualHull(sketch, HullOptions{}, result.diag);
    result.times.hull_s = secondsSince(th);
    if (!hull.ok) return result;
    result.hull = hull.stats;
    say("initialize: hull " + std::to_string(hull.stats.hull_faces) + " faces, " +
        std::to_string(hull.stats.removed_faces) + " trimmed by borders");

    const auto tt = std::chrono::steady_clock::now();
    auto tess = tessellate(sketch, hull.mesh, options, result);
    result.times.tessellate_s = secondsSince(tt);
    if (!tess) return result;
    say("initialize: tessellation " + std::to_string(tess->mesh.mesh.n_vertices()) + " vertices at " +
        std::to_string(result.target_edge_mm) + " mm, " + std::to_string(tess->stats.sheets) + " sheets, " +
        std::to_string(tess->stats.feature_runs) + " feature curves");

    const auto ts = std::chrono::steady_clock::now();
    result.model = tess->mesh;
    taubinSmooth(result.model.mesh, tess->constraints);
    result.times.smooth_s = secondsSince(ts);
    result.tessellation = std::move(*tess);
    result.developability = measureDevelopability(result.model, sketch.settings.developable_threshold_deg_per_m2);
    say("initialize: draft model smoothed, " + std::to_string(result.developability.percent_developable) + " % developable");
    result.times.initialize_s = secondsSince(t0);
    result.ok = true;
  } catch (const std::exception& e) {
    result.diag.error(Code::Internal, std::string("Internal failure while modeling: ") + e.what());
  }
  result.times.total_s = secondsSince(t0);
  return result;
}

}  // namespace sf
