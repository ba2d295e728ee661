#include "unfold/disk_cut.h"

#include "unfold/panel_paths.h"

#include <algorithm>
#include <cmath>

namespace sf {

DiskCut diskCut(const ModelMesh& model, const PanelMesh& panel) {
  DiskCut cut;
  const auto& loops = panel.boundary_loops;
  if (panel.handles() != 0 || loops.size() < 2) return cut;
  std::vector<int> loop_of(static_cast<size_t>(panel.V.rows()), -1);
  for (size_t l = 0; l < loops.size(); ++l)
    for (int v : loops[l]) loop_of[static_cast<size_t>(v)] = static_cast<int>(l);
  const size_t longest = static_cast<size_t>(std::max_element(loops.begin(), loops.end(), [](const auto& a, const auto& b) {
                                                return a.size() < b.size();
                                              }) - loops.begin());
  std::vector<bool> joined(loops.size(), false);
  joined[longest] = true;
  std::vector<int> sources = loops[longest];
  const TriMesh& m = model.mesh;
  for (size_t round = 1; round < loops.size(); ++round) {
    // The nearest vertex of a loop not joined yet: no vertex on the way is on a loop, or it
    // would be nearer.
    const PanelPaths paths = panelShortestPaths(panel, sources);
    int nearest = -1;
    for (size_t v = 0; v < loop_of.size(); ++v)
      if (loop_of[v] >= 0 && !joined[static_cast<size_t>(loop_of[v])] &&
          (nearest < 0 || paths.distance[v] < paths.distance[static_cast<size_t>(nearest)]))
        nearest = static_cast<int>(v);
    if (nearest < 0 || !std::isfinite(paths.distance[static_cast<size_t>(nearest)])) return {};
    const std::vector<int> path = pathToSource(paths, nearest);
    for (size_t k = 0; k + 1 < path.size(); ++k) {
      const auto h = m.find_halfedge(TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(path[k])]),
                                     TriMesh::VertexHandle(panel.model_vertex[static_cast<size_t>(path[k + 1])]));
      if (!h.is_valid()) return {};
      cut.model_edges.push_back(m.edge_handle(h).idx());
    }
    const int loop = loop_of[static_cast<size_t>(nearest)];
    cut.paths.push_back({panel.V.row(path.back()).transpose(), panel.V.row(nearest).transpose(),
                         paths.distance[static_cast<size_t>(nearest)], loop});
    joined[static_cast<size_t>(loop)] = true;
    sources.insert(sources.end(), path.begin(), path.end());
    sources.insert(sources.end(), loops[static_cast<size_t>(loop)].begin(), loops[static_cast<size_t>(loop)].end());
  }
  return cut;
}

}  // namespace sf
