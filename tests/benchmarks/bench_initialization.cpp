// Benchmark of the initialization stage (hull + tessellation + smoothing) on the ankle boot at
// about 2k, 8k and 32k vertices. Prints figures; asserts nothing about time, and fails (exit 1)
// when a figure leaves the bounds below.
#include "pipeline/memory_use.h"
#include "pipeline/pipeline.h"
#include "support/examples.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace sf;

int main() {
  sf::keepFreedMemoryForReuse();
  const std::optional<Sketch> boot = test::readExample("boot");
  if (!boot) return 1;
  std::printf("boot initialization (median of 3 runs per size)\n");
  std::printf("%8s %9s %9s %8s %9s %11s %9s %10s %7s\n", "asked", "vertices", "faces", "edge_mm", "hull_ms", "tessell_ms",
              "smooth_ms", "total_ms", "rounds");
  for (int asked : {2000, 8000, 32000}) {
    // Find the edge length for the count once, then time runs at that edge length.
    PipelineOptions find;
    find.initialize_only = true;
    find.target_vertices = asked;
    const PipelineResult found = runPipeline(*boot, find);
    Sketch sketch = *boot;
    sketch.settings.target_edge_mm = found.target_edge_mm;
    std::vector<PipelineResult> runs;
    for (int k = 0; k < 3; ++k) {
      PipelineOptions options;
      options.initialize_only = true;
      runs.push_back(runPipeline(sketch, options));
      if (!runs.back().ok) {
        std::fprintf(stderr, "the pipeline failed at %d vertices\n", asked);
        return 1;
      }
    }
    std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.times.total_s < b.times.total_s; });
    const PipelineResult& r = runs[1];
    std::printf("%8d %9zu %9zu %8.2f %9.1f %11.1f %9.1f %10.1f %7d\n", asked, r.model.mesh.n_vertices(),
                r.model.mesh.n_faces(), r.target_edge_mm, 1e3 * r.times.hull_s, 1e3 * r.times.tessellate_s,
                1e3 * r.times.smooth_s, 1e3 * r.times.initialize_s, r.tessellation.stats.mesh_rounds);
    // Bounds: a vertex count within half of the one asked, and every triangle with an angle
    // below 20 degrees forced by a constraint but a handful.
    const int n = static_cast<int>(r.model.mesh.n_vertices());
    if (std::abs(n - asked) > asked / 2 || r.tessellation.stats.unforced_small_angles > 10) {
      std::fprintf(stderr, "%d vertices asked: %d made, %d unforced small angles\n", asked, n, r.tessellation.stats.unforced_small_angles);
      return 1;
    }
  }
  return 0;
}
