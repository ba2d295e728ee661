// Benchmark of the unfolding: ABF++ (angles, then positions) against CGAL's LSCM on the same
// panels, a spherical cap of about 2k, 10k and 50k faces (irregular grid). Prints time, Newton
// iterations and the mean and max angle error (3D corner angles against pattern angles). Fails
// (exit 1) when ABF++ does not converge, turns a triangle over, or errs more than LSCM on average.
#include "support/grid_meshes.h"
#include "unfold/abf_plus_plus.h"
#include "unfold/angles_to_positions.h"
#include "unfold/lscm.h"
#include "unfold/panel_cut.h"
#include "unfold/pattern_figures.h"
#include "pipeline/memory_use.h"

#include <chrono>
#include <cstdio>

using namespace sf;

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  sf::keepFreedMemoryForReuse();
  std::printf("unfolding a spherical cap (radius 100 mm, 120 mm square), ABF++ vs CGAL LSCM\n");
  std::printf("%8s | %9s %9s %6s %10s %9s %6s %7s | %9s %10s %9s %6s\n", "faces", "abf_ms", "angles_ms", "newton", "residual", "mean_deg",
              "max", "flips", "lscm_ms", "mean_deg", "max", "flips");
  bool out_of_bounds = false;
  for (int n : {32, 71, 158}) {
    const test::GridMesh g = test::sphereCap(100, 60, n);
    const auto loops = boundaryLoops(g.F, static_cast<int>(g.V.rows()));
    auto t0 = std::chrono::steady_clock::now();
    const AbfResult abf = abfPlusPlus(g.V, g.F);
    const double angles_ms = since(t0);
    const auto uv = abf.converged ? positionsFromAngles(g.V, g.F, abf.angles) : std::nullopt;
    const double abf_ms = since(t0);
    t0 = std::chrono::steady_clock::now();
    const auto lscm = cgalLscm(g.V, g.F);
    const double lscm_ms = since(t0);
    if (!uv || !lscm) {
      std::fprintf(stderr, "%ld faces: %s failed\n", static_cast<long>(g.F.rows()), uv ? "LSCM" : "ABF++");
      return 1;
    }
    const PatternFigures a = measurePattern(g.V, g.F, *uv, loops), l = measurePattern(g.V, g.F, *lscm, loops);
    std::printf("%8ld | %9.1f %9.1f %6d %10.1e %9.4f %6.2f %7d | %9.1f %10.4f %9.2f %6d\n", static_cast<long>(g.F.rows()), abf_ms, angles_ms,
                abf.iterations, abf.residual, a.angle_error_mean_deg, a.angle_error_max_deg, a.flipped_triangles, lscm_ms,
                l.angle_error_mean_deg, l.angle_error_max_deg, l.flipped_triangles);
    if (!abf.converged || a.flipped_triangles > 0 || a.angle_error_mean_deg > l.angle_error_mean_deg) {
      std::fprintf(stderr, "%ld faces: ABF++ out of bounds\n", static_cast<long>(g.F.rows()));
      out_of_bounds = true;
    }
  }
  return out_of_bounds ? 1 : 0;
}
