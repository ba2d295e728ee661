#include "unfold/seam_suggestion.h"

#include <cstdio>
#include <limits>
#include <queue>

namespace sf {
namespace {

// Dijkstra over the panel's edges (lengths in mm) from a set of sources; returns the distances
// and each vertex's predecessor.
struct Paths {
  std::vector<double> distance;
  std::vector<int> previous;
};

Paths shortestPaths(const PanelMesh& panel, const std::vector<int>& sources) {
  const size_t n = static_cast<size_t>(panel.V.rows());
  std::vector<std::vector<int>> adjacent(n);
  for (Eigen::Index f = 0; f < panel.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) adjacent[static_cast<size_t>(panel.F(f, k))].push_back(panel.F(f, (k + 1) % 3)),
                                adjacent[static_cast<size_t>(panel.F(f, (k + 1) % 3))].push_back(panel.F(f, k));
  Paths p{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<int>(n, -1)};
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int s : sources) {
    p.distance[static_cast<size_t>(s)] = 0;
    queue.push({0, s});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > p.distance[static_cast<size_t>(v)]) continue;
    for (int w : adjacent[static_cast<size_t>(v)]) {
      const double dw = d + (panel.V.row(v) - panel.V.row(w)).norm();
      if (dw < p.distance[static_cast<size_t>(w)]) {
        p.distance[static_cast<size_t>(w)] = dw;
        p.previous[static_cast<size_t>(w)] = v;
        queue.push({dw, w});
      }
    }
  }
  return p;
}

// The end of the path from `v` back to the sources.
int sourceOf(const Paths& p, int v) {
  while (p.previous[static_cast<size_t>(v)] >= 0) v = p.previous[static_cast<size_t>(v)];
  return v;
}

std::string point(const PanelMesh& panel, int v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f) mm", panel.V(v, 0), panel.V(v, 1), panel.V(v, 2));
  return text;
}

}  // namespace

std::string describeNonDiskPanel(const PanelMesh& panel, const std::vector<double>& defect, const std::string& name) {
  const size_t loops = panel.boundary_loops.size();
  const int genus = (2 - panel.euler_characteristic - static_cast<int>(loops)) / 2;
  std::string text = name + " is not a topological disk (" + std::to_string(loops) + " boundary loop(s), " +
                     std::to_string(genus) + " handle(s)) and cannot be flattened without a cut";
  if (panel.V.rows() == 0) return text;
  int worst = 0;
  for (Eigen::Index v = 0; v < panel.V.rows(); ++v)
    if (defect[static_cast<size_t>(panel.model_vertex[static_cast<size_t>(v)])] >
        defect[static_cast<size_t>(panel.model_vertex[static_cast<size_t>(worst)])])
      worst = static_cast<int>(v);
  const Paths from_worst = shortestPaths(panel, {worst});
  if (loops >= 2) {
    // Nearest points of two boundary loops, each joined to the worst point.
    int ends[2];
    for (int l = 0; l < 2; ++l) {
      const Paths to_loop = shortestPaths(panel, panel.boundary_loops[static_cast<size_t>(l)]);
      ends[l] = sourceOf(to_loop, worst);
    }
    return text + ": add a seam from " + point(panel, ends[0]) + " on one boundary to " + point(panel, ends[1]) +
           " on the other, along the shortest path through the highest-error point " + point(panel, worst) + ".";
  }
  if (loops == 0) {
    int far = worst;
    for (Eigen::Index v = 0; v < panel.V.rows(); ++v)
      if (from_worst.distance[static_cast<size_t>(v)] > from_worst.distance[static_cast<size_t>(far)] &&
          std::isfinite(from_worst.distance[static_cast<size_t>(v)]))
        far = static_cast<int>(v);
    return text + ": add a seam from its highest-error point " + point(panel, worst) + " to " + point(panel, far) +
           ", along the shortest path between them.";
  }
  return text + ": add a seam across each handle, through the highest-error point " + point(panel, worst) + ".";
}

}  // namespace sf
