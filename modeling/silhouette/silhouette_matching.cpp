#include "silhouette/silhouette_matching.h"

#include "sketch/view_frame.h"

namespace sf {

FixedCoordinates featureCoordinates(const std::vector<VertexConstraint>& constraints) {
  FixedCoordinates fixed(constraints.size());
  for (size_t v = 0; v < constraints.size(); ++v) {
    const VertexConstraint& c = constraints[v];
    if (c.kind == VertexConstraint::Kind::Fixed) {
      for (int k = 0; k < 3; ++k) fixed.fix(static_cast<int>(v), k, c.target[k]);
    } else if (c.kind == VertexConstraint::Kind::SlideAlongDepth) {
      const ViewFrame f = ViewFrame::of(c.view);
      fixed.fix(static_cast<int>(v), f.u_axis, c.target[f.u_axis]);
      fixed.fix(static_cast<int>(v), f.v_axis, c.target[f.v_axis]);
    }
  }
  return fixed;
}

void fixGauge(FixedCoordinates& fixed, const TriMesh& current) {
  for (int k = 0; k < 3; ++k) {
    bool any = false;
    for (const auto& f : fixed.fixed) any = any || f[static_cast<size_t>(k)];
    if (!any && current.n_vertices() > 0) fixed.fix(0, k, current.point(TriMesh::VertexHandle(0))[k]);
  }
}

void holdSilhouetteEdges(const std::vector<StrokeSelection>& selection, const TriMesh& H, FixedCoordinates& fixed,
                         const FixedCoordinates& features) {
  for (const StrokeSelection& s : selection) {
    const ViewFrame f = ViewFrame::of(s.stroke.view);
    for (const SilhouetteEdge& e : s.edges)
      for (int v : {e.a, e.b}) {
        const auto& p = H.point(TriMesh::VertexHandle(v));
        for (int axis : {f.u_axis, f.v_axis})
          if (!features.fixed[static_cast<size_t>(v)][static_cast<size_t>(axis)]) fixed.fix(v, axis, p[axis]);
      }
  }
}

std::optional<std::vector<Eigen::Vector3d>> matchSilhouettes(As2DAsPossibleSolver& solver, const TriMesh& M,
                                                             const TriMesh& H, const std::vector<StrokeSelection>& selection,
                                                             const std::vector<VertexConstraint>& constraints) {
  const FixedCoordinates features = featureCoordinates(constraints);
  FixedCoordinates fixed = features;
  holdSilhouetteEdges(selection, H, fixed, features);
  fixGauge(fixed, M);
  return solver.solve(M, std::vector<Eigen::Matrix3d>(M.n_faces(), Eigen::Matrix3d::Identity()), fixed);
}

}  // namespace sf
