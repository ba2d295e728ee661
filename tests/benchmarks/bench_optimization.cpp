// Benchmark of the optimization loop on the ankle boot at about 2k, 8k and 32k vertices: time
// per iteration, iterations, percent_developable of the draft, after the loop and after the Ceres
// polish (run here although the pipeline's default leaves it out). Prints figures; asserts
// nothing about time. Not run by ctest (the 32k case takes
// minutes): build/bin/bench_optimization [vertices ...].
#include "pipeline/pipeline.h"
#include "support/examples.h"
#include "pipeline/memory_use.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>
#include <numeric>

using namespace sf;

int main(int argc, char** argv) {
  sf::keepFreedMemoryForReuse();
  // Sizes to run (vertices asked), default 2k, 8k and 32k.
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::atoi(argv[i]));
  if (sizes.empty()) sizes = {2000, 8000, 32000};
  const std::optional<Sketch> boot = test::readExample("boot");
  if (!boot) return 1;
  std::printf("boot optimization loop\n");
  std::printf("%8s %9s %6s %12s %9s %9s %9s %10s\n", "asked", "vertices", "iters", "ms_per_iter", "draft_%", "loop_%",
              "polish_%", "polish_ms");
  for (int asked : sizes) {
    PipelineOptions options;
    options.target_vertices = asked;
    options.polish = true;
    const PipelineResult r = runPipeline(*boot, options);
    if (!r.ok) {
      std::fprintf(stderr, "the pipeline failed at %d vertices\n", asked);
      return 1;
    }
    const auto& t = r.times.per_iteration_s;
    const double mean_ms = t.empty() ? 0 : 1e3 * std::accumulate(t.begin(), t.end(), 0.0) / t.size();
    std::printf("%8d %9zu %6d %12.1f %9.2f %9.2f %9.2f %10.0f\n", asked, r.model.mesh.n_vertices(), r.loop.iterations, mean_ms,
                r.draft_percent_developable, r.loop_percent_developable, r.developability.percent_developable,
                1e3 * r.times.polish_s);
    const LoopStageTimes& s = r.loop.stages;
    const double n = std::max(1, r.loop.iterations) / 1e3;  // per iteration, ms
    std::printf("%8s ms per iteration: cone fitting %.1f, developability solve %.1f, local flattening %.1f, zippering %.1f, "
                "matching %.1f, measuring %.1f\n",
                "", s.cone_fitting / n, s.developability / n, s.local_flattening / n, s.zippering / n, s.matching / n, s.measuring / n);
  }
  return 0;
}
