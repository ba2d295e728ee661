#include "pipeline/pipeline.h"

#include "sketch/validate_sketch.h"

#include <chrono>
#include <exception>

namespace sf {
namespace {

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
    result.model = std::move(hull.mesh);
    say("initialize: hull " + std::to_string(hull.stats.hull_faces) + " faces, " +
        std::to_string(hull.stats.removed_faces) + " trimmed by borders");
    result.times.initialize_s = secondsSince(t0);
    result.ok = true;
  } catch (const std::exception& e) {
    result.diag.error(Code::Internal, std::string("Internal failure while modeling: ") + e.what());
  }
  result.times.total_s = secondsSince(t0);
  return result;
}

}  // namespace sf
