#include "unfold/panel_paths.h"

#include <limits>
#include <queue>

namespace sf {

PanelPaths panelShortestPaths(const PanelMesh& panel, const std::vector<int>& sources, const std::function<double(int, int)>& cost) {
  const size_t n = static_cast<size_t>(panel.V.rows());
  std::vector<std::vector<int>> adjacent(n);
  for (Eigen::Index f = 0; f < panel.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = panel.F(f, k), w = panel.F(f, (k + 1) % 3);
      adjacent[static_cast<size_t>(v)].push_back(w);
      adjacent[static_cast<size_t>(w)].push_back(v);
    }
  auto length = [&](int v, int w) { return (panel.V.row(v) - panel.V.row(w)).norm(); };
  PanelPaths p{std::vector<double>(n, std::numeric_limits<double>::infinity()), std::vector<int>(n, -1)};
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
      const double dw = d + (cost ? cost(v, w) : length(v, w));
      if (dw < p.distance[static_cast<size_t>(w)]) {
        p.distance[static_cast<size_t>(w)] = dw;
        p.previous[static_cast<size_t>(w)] = v;
        queue.push({dw, w});
      }
    }
  }
  return p;
}

std::vector<int> pathToSource(const PanelPaths& paths, int v) {
  std::vector<int> path;
  for (; v >= 0; v = paths.previous[static_cast<size_t>(v)]) path.push_back(v);
  return path;
}

}  // namespace sf
