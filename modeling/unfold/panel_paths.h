// Shortest paths over a cut panel's edges (Dijkstra), for the seam the unfolding advises for a
// panel that is not a disk (seam_suggestion) and the cuts suggest/ proposes. Panel vertex ids.
#pragma once

#include "unfold/panel_cut.h"

#include <functional>
#include <vector>

namespace sf {

struct PanelPaths {
  std::vector<double> distance;  // per panel vertex: to the nearest source (infinity if unreachable)
  std::vector<int> previous;     // per panel vertex: the next vertex toward that source (-1 at a source)
};

// From every source at once. An edge (v, w) costs cost(v, w), which must be symmetric and
// positive; without a cost function, its length (mm).
PanelPaths panelShortestPaths(const PanelMesh& panel, const std::vector<int>& sources,
                              const std::function<double(int, int)>& cost = {});

// The path from v to its nearest source: v first, the source last (just {v} for a vertex that
// cannot reach one: check its distance first).
std::vector<int> pathToSource(const PanelPaths& paths, int v);

}  // namespace sf
