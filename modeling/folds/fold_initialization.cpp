#include "folds/fold_initialization.h"

#include "diagnostics/expects.h"
#include "silhouette/silhouette_matching.h"
#include "sketch/outline.h"
#include "sketch/view_frame.h"

#include <Eigen/Geometry>

#include <map>
#include <queue>

namespace sf {
namespace {

struct Segment {
  Eigen::Vector3d a, b;  // along the stroke's drawing direction
  View view;
  Bulge bulge;
};

Eigen::Vector3d faceNormal(const TriMesh& m, TriMesh::FaceHandle f) {
  auto it = m.cfv_iter(f);
  const Eigen::Vector3d p0 = toEigen(m.point(*it++)), p1 = toEigen(m.point(*it++)), p2 = toEigen(m.point(*it));
  return (p1 - p0).cross(p2 - p0).normalized();
}

Eigen::Vector3d faceCentroid(const TriMesh& m, TriMesh::FaceHandle f) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (auto v : m.fv_range(f)) c += toEigen(m.point(v));
  return c / 3;
}

// The rotation about `axis` with the sign `sign` (+1/-1) and the smallest magnitude bringing n
// to angle `theta` with w; the closest reachable angle if none does.
double foldAngle(const Eigen::Vector3d& axis, const Eigen::Vector3d& n, const Eigen::Vector3d& w, double theta, double sign) {
  auto miss = [&](double a) { return std::acos(std::clamp((Eigen::AngleAxisd(a, axis) * n).dot(w), -1.0, 1.0)) - theta; };
  double best = 0, best_miss = std::abs(miss(0));
  double prev = 0, prev_miss = miss(0);
  constexpr int kSteps = 180;
  for (int i = 1; i <= kSteps; ++i) {
    const double a = sign * M_PI * i / kSteps, m = miss(a);
    if ((m > 0) != (prev_miss > 0)) {  // bisect the crossing
      double lo = prev, hi = a;
      for (int k = 0; k < 40; ++k) {
        const double mid = 0.5 * (lo + hi);
        ((miss(mid) > 0) == (prev_miss > 0) ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
    if (std::abs(m) < best_miss) best = a, best_miss = std::abs(m);
    prev = a, prev_miss = m;
  }
  return best;
}

}  // namespace

Eigen::Matrix3d rotationBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d axis = a.cross(b);
  const double s = axis.norm(), c = a.dot(b);
  if (s < 1e-12) {
    if (c > 0) return Eigen::Matrix3d::Identity();
    const Eigen::Vector3d perp = (std::abs(a.x()) < 0.9 ? a.cross(Eigen::Vector3d::UnitX()) : a.cross(Eigen::Vector3d::UnitY())).normalized();
    return Eigen::AngleAxisd(M_PI, perp).toRotationMatrix();
  }
  return Eigen::AngleAxisd(std::atan2(s, c), axis / s).toRotationMatrix();
}

std::optional<FoldTargets> initializeFolds(const Sketch& sketch, ModelMesh& M, const std::vector<VertexConstraint>& constraints,
                                           As2DAsPossibleSolver& solver, Diagnostics& diag) {
  SF_EXPECTS(constraints.size() == M.mesh.n_vertices());
  TriMesh& m = M.mesh;
  FoldTargets targets;
  targets.in_fold.assign(m.n_faces(), 0);
  targets.normal.assign(m.n_faces(), Eigen::Vector3d::Zero());
  const double lambda = sketch.material.foldRegionRadius_mm();
  const double theta = sketch.material.fold_angle_deg * M_PI / 180.0;

  // Fold contour segments, grouped by stroke.
  std::map<std::pair<int, int>, std::vector<Segment>> folds;
  std::map<std::pair<int, int>, std::vector<int>> sources;  // per fold: its vertices
  for (auto e : m.edges()) {
    const FeatureTag& t = M.feature(e);
    if (!t.valid() || t.type != StrokeType::Fold) continue;
    const Stroke& s = strokeAt(sketch, t.stroke);
    const ViewFrame f = ViewFrame::of(t.stroke.view);
    const auto h = m.halfedge_handle(e, 0);
    Eigen::Vector3d a = toEigen(m.point(m.from_vertex_handle(h))), b = toEigen(m.point(m.to_vertex_handle(h)));
    if (locateOnStroke(s, f.toCanvas(a)).arclength_mm > locateOnStroke(s, f.toCanvas(b)).arclength_mm) std::swap(a, b);
    const auto key = std::make_pair(static_cast<int>(t.stroke.view), t.stroke.stroke);
    folds[key].push_back({a, b, t.stroke.view, s.bulge});
    sources[key].push_back(m.from_vertex_handle(h).idx());
    sources[key].push_back(m.to_vertex_handle(h).idx());
  }
  if (folds.empty()) return targets;

  // Per face, the blended rotation (quaternion sum weighted by the fold weights).
  std::vector<Eigen::Vector4d> blend(m.n_faces(), Eigen::Vector4d::Zero());
  std::vector<double> weight_sum(m.n_faces(), 0.0);
  for (const auto& [key, segments] : folds) {
    // Geodesic distance from the contour, by Dijkstra along edges.
    std::vector<double> dist(m.n_vertices(), 1e300);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int v : sources.at(key)) dist[static_cast<size_t>(v)] = 0, queue.push({0, v});
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[static_cast<size_t>(v)] || d > lambda) continue;
      for (auto w : m.vv_range(TriMesh::VertexHandle(v))) {
        const double nd = d + (m.point(w) - m.point(TriMesh::VertexHandle(v))).norm();
        if (nd < dist[w.idx()]) dist[w.idx()] = nd, queue.push({nd, w.idx()});
      }
    }
    for (auto f : m.faces()) {
      double d = 0;
      for (auto v : m.fv_range(f)) d += dist[v.idx()] / 3;
      if (d >= lambda) continue;
      const Eigen::Vector3d c = faceCentroid(m, f);
      // The nearest contour segment, and which side of it the face lies on in the view.
      const Segment* near = nullptr;
      double best = 1e300;
      for (const Segment& s : segments) {
        const double t = std::clamp((c - s.a).dot(s.b - s.a) / std::max((s.b - s.a).squaredNorm(), 1e-300), 0.0, 1.0);
        const double dd = (s.a + t * (s.b - s.a) - c).norm();
        if (dd < best) best = dd, near = &s;
      }
      const ViewFrame frame = ViewFrame::of(near->view);
      const Eigen::Vector2d a2 = frame.toCanvas(near->a), b2 = frame.toCanvas(near->b), c2 = frame.toCanvas(c);
      const double side = (b2 - a2).x() * (c2 - a2).y() - (b2 - a2).y() * (c2 - a2).x();
      if (side <= 0) continue;  // the fold lies on the stroke's left
      const Eigen::Vector3d axis = (near->b - near->a).normalized(), w = frame.towardViewer();
      // Out: the fold's side moves toward the viewer under the rotation.
      const double toward = axis.cross(c - near->a).dot(w);
      const double sign = (toward >= 0 ? 1.0 : -1.0) * (near->bulge == Bulge::Out ? 1.0 : -1.0);
      const double alpha = foldAngle(axis, faceNormal(m, f), w, theta, sign);
      const double weight = 0.5 * (1 + std::cos(M_PI * d / lambda));  // 1 at the contour, 0 at the border
      Eigen::Quaterniond q(Eigen::AngleAxisd(weight * alpha, axis));
      Eigen::Vector4d qv(q.w(), q.x(), q.y(), q.z());
      if (blend[f.idx()].dot(qv) < 0) qv = -qv;  // same hemisphere before summing
      blend[f.idx()] += weight * qv;
      weight_sum[f.idx()] += weight;
    }
  }
  std::vector<Eigen::Matrix3d> T(m.n_faces(), Eigen::Matrix3d::Identity());
  for (auto f : m.faces()) {
    if (weight_sum[f.idx()] <= 0) continue;
    const Eigen::Vector4d qv = blend[f.idx()].normalized();
    const Eigen::Matrix3d R = Eigen::Quaterniond(qv[0], qv[1], qv[2], qv[3]).toRotationMatrix();
    T[f.idx()] = R;
    targets.in_fold[f.idx()] = 1;
    targets.normal[f.idx()] = R * faceNormal(m, f);
    ++targets.fold_faces;
  }
  FixedCoordinates fixed = featureCoordinates(constraints);
  fixGauge(fixed, m);
  Diagnostics unsolved;
  const auto bent = solver.solve(m, T, fixed, unsolved);
  if (!bent) {
    diag.error(Code::Internal, "The fold deformation could not be solved. " + firstMessage(unsolved));
    return std::nullopt;
  }
  for (auto v : m.vertices()) m.set_point(v, {(*bent)[v.idx()].x(), (*bent)[v.idx()].y(), (*bent)[v.idx()].z()});
  m.update_normals();
  return targets;
}

}  // namespace sf
