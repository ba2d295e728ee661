#include "unfold/seam_suggestion.h"

#include "unfold/panel_paths.h"

#include <cmath>
#include <cstdio>

namespace sf {
namespace {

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
  const PanelPaths from_worst = panelShortestPaths(panel, {worst});
  if (loops >= 2) {
    // Nearest points of two boundary loops, each joined to the worst point.
    int ends[2];
    for (int l = 0; l < 2; ++l) {
      const PanelPaths to_loop = panelShortestPaths(panel, panel.boundary_loops[static_cast<size_t>(l)]);
      ends[l] = pathToSource(to_loop, worst).back();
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
