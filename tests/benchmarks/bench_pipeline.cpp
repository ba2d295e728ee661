// Benchmark of the whole pipeline (issue 22's budgets): for the five examples and the boot at
// about 2k, 8k and 32k vertices, each stage's time, the loop's time per iteration, the pipeline's
// total, the whole `sketchfold-cli run` process (outputs written), and the pattern figures.
// Median of 3 runs (by pipeline total); prints figures, asserts nothing about time. The growth
// exponent of the pipeline time from 2k to 32k ends the table. It fails (exit 1) when a figure
// leaves generous bounds: a constraint not met, a vertex count 25 % off the one asked, a worst
// pattern area error over 25 % or an L2 stretch over 1.2 (the examples' are at most 20 % and 1.09).
//   build/bin/bench_pipeline [--quick]   (--quick: one run each, no 32k; what ctest runs)
#include "pipeline/memory_use.h"
#include "pipeline/pipeline.h"
#include "silhouette/constraint_figures.h"
#include "support/examples.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <vector>

using namespace sf;

namespace {

struct Case {
  std::string example;
  int vertices = 0;  // 0: the example's own target_edge_mm
};

// The whole CLI process for the case, seconds (its outputs go to a temporary folder).
double processSeconds(const Case& c) {
  QTemporaryDir out;
  QStringList args{"run", QString::fromStdString(test::examplePath(c.example)), "-o", out.path(), "--quiet"};
  if (c.vertices > 0) args << "--target-vertices" << QString::number(c.vertices);
  QElapsedTimer clock;
  clock.start();
  QProcess p;
  p.start(SKETCHFOLD_CLI, args);
  p.waitForFinished(600000);
  return clock.nsecsElapsed() * 1e-9;
}

}  // namespace

int main(int argc, char** argv) {
  sf::keepFreedMemoryForReuse();
  QCoreApplication app(argc, argv);
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int runs = quick ? 1 : 3;
  std::vector<Case> cases;
  for (const std::string& name : test::exampleNames()) cases.push_back({name, 0});
  for (int v : quick ? std::vector<int>{2000, 8000} : std::vector<int>{2000, 8000, 32000}) cases.push_back({"boot", v});
  std::printf("pipeline (median of %d run(s)), ms; area error and edge p95 are the worst pattern's, %%\n", runs);
  std::printf("%-11s %6s %7s %6s %8s %7s %6s %9s %7s %7s %8s %8s %6s %6s %7s\n", "example", "asked", "verts", "hull", "tessell",
              "smooth", "iters", "ms/iter", "unfold", "total", "process", "area_%", "p95_%", "L2", "pieces");
  double t2k = 0, t32k = 0;
  int v2k = 0, v32k = 0;
  int out_of_bounds = 0;
  auto check = [&](bool within, const Case& c, const char* what, double value) {
    if (within) return;
    std::fprintf(stderr, "%s at %d vertices: %s (%g)\n", c.example.c_str(), c.vertices, what, value);
    ++out_of_bounds;
  };
  for (const Case& c : cases) {
    const std::optional<Sketch> sketch = test::readExample(c.example);
    if (!sketch) return 1;
    std::vector<PipelineResult> results;
    std::vector<double> process;
    for (int k = 0; k < runs; ++k) {
      PipelineOptions options;
      options.target_vertices = c.vertices;
      results.push_back(runPipeline(*sketch, options));
      if (!results.back().ok) {
        std::fprintf(stderr, "%s at %d vertices: the pipeline failed\n", c.example.c_str(), c.vertices);
        return 1;
      }
      process.push_back(processSeconds(c));
    }
    std::sort(results.begin(), results.end(), [](const auto& a, const auto& b) { return a.times.total_s < b.times.total_s; });
    std::sort(process.begin(), process.end());
    const PipelineResult& r = results[results.size() / 2];
    const auto& it = r.times.per_iteration_s;
    const double loop_s = std::accumulate(it.begin(), it.end(), 0.0);
    const int vertices = static_cast<int>(r.model.mesh.n_vertices());
    std::printf("%-11s %6d %7d %6.0f %8.0f %7.0f %6zu %9.1f %7.0f %7.0f %8.0f %8.2f %6.1f %6.3f %7zu\n", c.example.c_str(), c.vertices,
                vertices, 1e3 * r.times.hull_s, 1e3 * r.times.tessellate_s, 1e3 * r.times.smooth_s, it.size(),
                it.empty() ? 0.0 : 1e3 * loop_s / it.size(), 1e3 * r.times.unfold_s, 1e3 * r.times.total_s,
                1e3 * process[process.size() / 2], 100 * r.unfolding.worst_area_error, 100 * r.unfolding.worst_edge_error_p95,
                r.unfolding.l2_stretch, r.unfolding.patterns.size());
    const ConstraintFigures& k = r.constraints;
    check(k.silhouette_max_dev_mm <= 1e-6, c, "silhouette off its stroke, mm", k.silhouette_max_dev_mm);
    check(k.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm, c, "protrusion past an outline, mm", k.silhouette_max_protrusion_mm);
    check(k.silhouette_coverage == 1.0, c, "silhouette coverage", k.silhouette_coverage);
    check(k.feature_max_dev_mm <= 1e-6, c, "feature off its stroke, mm", k.feature_max_dev_mm);
    check(c.vertices == 0 || std::abs(vertices - c.vertices) <= 0.25 * c.vertices, c, "vertices", vertices);
    check(!r.unfolding.patterns.empty() && r.unfolding.worst_area_error <= 0.25, c, "worst pattern area error", r.unfolding.worst_area_error);
    check(r.unfolding.l2_stretch <= 1.2, c, "L2 stretch", r.unfolding.l2_stretch);
    if (c.vertices == 2000) t2k = r.times.total_s, v2k = vertices;
    if (c.vertices == 32000) t32k = r.times.total_s, v32k = vertices;
  }
  if (t2k > 0 && t32k > 0)
    std::printf("growth from %d to %d vertices: time ~ V^%.2f\n", v2k, v32k, std::log(t32k / t2k) / std::log(double(v32k) / v2k));
  return out_of_bounds == 0 ? 0 : 1;
}
