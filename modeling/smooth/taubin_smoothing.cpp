#include "smooth/taubin_smoothing.h"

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
  const size_t n = mesh.n_vertices();
  std::vector<Eigen::Vector3d> p(n), next(n);
  for (auto v : mesh.vertices()) {
    const auto q = mesh.point(v);
    p[v.idx()] = applyConstraint(constraints[v.idx()], Eigen::Vector3d(q[0], q[1], q[2]));
  }
  // Fujiwara weights (inverse edge length, Taubin 1995 §4) from the input mesh: a graded mesh
  // (fine at the rims, coarse inside) would otherwise drift and ripple along its creases.
  std::vector<std::vector<std::pair<int, double>>> ring(n);
  for (auto v : mesh.vertices()) {
    double total = 0;
    for (auto w : mesh.vv_range(v)) {
      const double len = std::max((p[w.idx()] - p[v.idx()]).norm(), 1e-12);
      ring[v.idx()].push_back({w.idx(), 1.0 / len});
      total += 1.0 / len;
    }
    for (auto& [w, weight] : ring[v.idx()]) weight /= total;
  }
  auto step = [&](double factor) {
    for (auto v : mesh.vertices()) {
      Eigen::Vector3d average = Eigen::Vector3d::Zero();
      for (const auto& [w, weight] : ring[v.idx()]) average += weight * p[static_cast<size_t>(w)];
      const Eigen::Vector3d moved = ring[v.idx()].empty() ? p[v.idx()] : Eigen::Vector3d(p[v.idx()] + factor * (average - p[v.idx()]));
      next[v.idx()] = applyConstraint(constraints[v.idx()], moved);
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
