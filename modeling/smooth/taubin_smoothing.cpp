#include "smooth/taubin_smoothing.h"

#include "diagnostics/expects.h"
#include "sketch/view_frame.h"

namespace sf {

Eigen::Vector3d applyConstraint(const VertexConstraint& c, const Eigen::Vector3d& p) {
  switch (c.kind) {
    case VertexConstraint::Kind::Fixed: return c.target;
    case VertexConstraint::Kind::SlideAlongDepth: {
      const ViewFrame f = ViewFrame::of(c.view);
      return f.toWorld(f.toCanvas(c.target), f.depthOf(p));
    }
    case VertexConstraint::Kind::Free: break;
  }
  return p;
}

void taubinSmooth(TriMesh& mesh, const std::vector<VertexConstraint>& constraints, const TaubinOptions& options) {
  SF_EXPECTS(constraints.size() == mesh.n_vertices());
  const size_t n = mesh.n_vertices();
  std::vector<Eigen::Vector3d> p(n), next(n);
  for (auto v : mesh.vertices()) {
    const auto q = mesh.point(v);
    p[v.idx()] = applyConstraint(constraints[v.idx()], Eigen::Vector3d(q[0], q[1], q[2]));
  }
  // Fujiwara weights (inverse edge length, Taubin 1995 §4) from the input mesh: a graded mesh
  // (fine at the rims, coarse inside) would otherwise drift and ripple along its creases. The
  // rings are kept flat (vertex v's neighbours at [start[v], start[v + 1])): 400 passes read them.
  std::vector<int> start(n + 1, 0), neighbour;
  std::vector<double> weight;
  neighbour.reserve(6 * n), weight.reserve(6 * n);
  for (auto v : mesh.vertices()) {
    const size_t first = neighbour.size();
    double total = 0;
    for (auto w : mesh.vv_range(v)) {
      const double len = std::max((p[w.idx()] - p[v.idx()]).norm(), 1e-12);
      neighbour.push_back(w.idx());
      weight.push_back(1.0 / len);
      total += 1.0 / len;
    }
    for (size_t k = first; k < weight.size(); ++k) weight[k] /= total;
    start[v.idx() + 1] = static_cast<int>(neighbour.size());
  }
  for (size_t v = 1; v <= n; ++v) start[v] = std::max(start[v], start[v - 1]);  // a deleted vertex: no ring
  auto step = [&](double factor) {
    for (size_t v = 0; v < n; ++v) {
      if (start[v] == start[v + 1]) {
        next[v] = applyConstraint(constraints[v], p[v]);
        continue;
      }
      Eigen::Vector3d average = Eigen::Vector3d::Zero();
      for (int k = start[v]; k < start[v + 1]; ++k) average += weight[static_cast<size_t>(k)] * p[static_cast<size_t>(neighbour[static_cast<size_t>(k)])];
      const Eigen::Vector3d moved = p[v] + factor * (average - p[v]);
      next[v] = constraints[v].kind == VertexConstraint::Kind::Free ? moved : applyConstraint(constraints[v], moved);
    }
    std::swap(p, next);
  };
  for (int i = 0; i < options.iterations; ++i) {
    step(options.lambda);
    step(options.mu);
  }
  for (auto v : mesh.vertices()) mesh.set_point(v, {p[v.idx()].x(), p[v.idx()].y(), p[v.idx()].z()});
  mesh.update_normals();
}

}  // namespace sf
