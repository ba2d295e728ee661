#include "develop/polish_constraints.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"

#include <Eigen/SVD>

namespace sf {
namespace {

// A point within this distance (mm) of a segment end counts as sitting on that end.
constexpr double kAtEnd_mm = 1e-7;

Eigen::Vector3d canvasDirection(View view, const Eigen::Vector2d& d) {
  const ViewFrame f = ViewFrame::of(view);
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  w[f.u_axis] = d.x();
  w[f.v_axis] = d.y();
  return w;
}

// The point of the outlines closest to q, with the ends of the segment holding it.
struct OnOutline {
  Eigen::Vector2d point, a, b;
  double distance;
};
OnOutline closestOnOutlines(const std::vector<Outline>& outlines, const Eigen::Vector2d& q) {
  const OutlinePoint p = nearestOnOutlines(outlines, q);
  const Outline& o = outlines[static_cast<size_t>(p.outline)];
  return {p.at.point, o.point(p.at.segment), o.next(p.at.segment), p.at.distance};
}

// Calls visit(view, outlines, vertex, its canvas point) for every vertex in every view that has
// silhouettes.
template <typename Visit>
void forEachVertexInViews(const Sketch& sketch, const TriMesh& M, Visit visit) {
  for (View view : kAllViews) {
    const auto outlines = silhouetteOutlines(sketch, view);
    if (outlines.empty()) continue;
    const ViewFrame f = ViewFrame::of(view);
    for (auto v : M.vertices()) visit(view, outlines, v, f.toCanvas(toEigen(M.point(v))));
  }
}

// Moves the vertex by a world displacement if its free directions allow it exactly.
bool moveWithin(TriMesh& M, const PolishConstraints& c, int v, const Eigen::Vector3d& delta) {
  Eigen::Vector3d reachable = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& d : c.freeDirections(v)) reachable += d.dot(delta) * d;
  if ((reachable - delta).norm() > 1e-9 * std::max(1.0, delta.norm())) return false;
  const auto vh = TriMesh::VertexHandle(v);
  M.set_point(vh, M.point(vh) + TriMesh::Point(delta.x(), delta.y(), delta.z()));
  return true;
}

}  // namespace

void PolishConstraints::holdCanvas(int vertex, View view) {
  const ViewFrame f = ViewFrame::of(view);
  normals[static_cast<size_t>(vertex)].push_back(Eigen::Vector3d::Unit(f.u_axis));
  normals[static_cast<size_t>(vertex)].push_back(Eigen::Vector3d::Unit(f.v_axis));
}

void PolishConstraints::slideOn(int vertex, View view, const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  if ((q - a).norm() <= kAtEnd_mm || (q - b).norm() <= kAtEnd_mm || d.norm() <= kAtEnd_mm) {
    holdCanvas(vertex, view);
    return;
  }
  normals[static_cast<size_t>(vertex)].push_back(canvasDirection(view, Eigen::Vector2d(-d.y(), d.x()).normalized()));
  slides.push_back({vertex, view, a, b});
}

std::vector<Eigen::Vector3d> PolishConstraints::freeDirections(int vertex) const {
  const auto& n = normals[static_cast<size_t>(vertex)];
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(std::max<Eigen::Index>(3, static_cast<Eigen::Index>(n.size())), 3);
  for (size_t k = 0; k < n.size(); ++k) N.row(static_cast<Eigen::Index>(k)) = n[k].transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeFullV);
  std::vector<Eigen::Vector3d> free;
  for (int k = 0; k < 3; ++k)
    if (svd.singularValues()[k] <= 1e-6) free.push_back(svd.matrixV().col(k));
  return free;
}

PolishConstraints polishConstraints(const Sketch& sketch, const TriMesh& M, const std::vector<VertexConstraint>& constraints,
                                    const std::vector<StrokeSelection>& selection) {
  PolishConstraints c(M.n_vertices());
  for (size_t v = 0; v < constraints.size(); ++v) {
    const VertexConstraint& vc = constraints[v];
    if (vc.kind == VertexConstraint::Kind::Fixed)
      c.normals[v] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
    else if (vc.kind == VertexConstraint::Kind::SlideAlongDepth)
      c.holdCanvas(static_cast<int>(v), vc.view);
  }
  for (const StrokeSelection& s : selection) {
    const Outline outline = Outline::fromStroke(strokeAt(sketch, s.stroke));
    const ViewFrame f = ViewFrame::of(s.stroke.view);
    std::vector<char> done(M.n_vertices(), 0);
    for (const SilhouetteEdge& e : s.edges)
      for (int v : {e.a, e.b}) {
        if (done[static_cast<size_t>(v)]) continue;
        done[static_cast<size_t>(v)] = 1;
        const Eigen::Vector2d q = f.toCanvas(toEigen(M.point(TriMesh::VertexHandle(v))));
        const OnOutline on = closestOnOutlines({outline}, q);
        c.slideOn(v, s.stroke.view, q, on.a, on.b);
      }
  }
  return c;
}

std::vector<OutlineSide> outlineSides(const Sketch& sketch, const TriMesh& M, double band_mm, double leeway_mm) {
  std::vector<OutlineSide> sides;
  forEachVertexInViews(sketch, M, [&](View view, const std::vector<Outline>& outlines, TriMesh::VertexHandle v, const Eigen::Vector2d& q) {
    const OnOutline on = closestOnOutlines(outlines, q);
    const bool in = insideOutlines(outlines, q);
    if (in && on.distance > band_mm) return;
    // Outward: away from the region. The point's own side says which way that is, unless it
    // sits on the segment's line, where the region's orientation does.
    Eigen::Vector2d n = Eigen::Vector2d((on.b - on.a).y(), -(on.b - on.a).x()).normalized();
    const double s = n.dot(q - on.a);
    if (std::abs(s) > 1e-9 ? (s > 0) == in : insideOutlines(outlines, on.point + 1e-6 * n)) n = -n;
    sides.push_back({v.idx(), view, n, n.dot(on.a) + leeway_mm});
  });
  return sides;
}

int activateConstraints(const Sketch& sketch, TriMesh& M, PolishConstraints& c, double tolerance_mm) {
  int moved = 0;
  // S-edge ends past their segment: back to its end, held there.
  std::vector<PolishConstraints::Slide> kept;
  for (const auto& s : c.slides) {
    const ViewFrame f = ViewFrame::of(s.view);
    const Eigen::Vector2d q = f.toCanvas(toEigen(M.point(TriMesh::VertexHandle(s.vertex)))), d = s.b - s.a;
    const double t = (q - s.a).dot(d) / d.squaredNorm();
    if (t >= 0 && t <= 1) {
      kept.push_back(s);
      continue;
    }
    const Eigen::Vector2d end = t < 0 ? s.a : s.b;
    if (moveWithin(M, c, s.vertex, canvasDirection(s.view, end - q))) ++moved;
    c.holdCanvas(s.vertex, s.view);
  }
  c.slides = std::move(kept);
  // Vertices outside a view's silhouettes: onto the nearest outline point, sliding along it.
  forEachVertexInViews(sketch, M, [&](View view, const std::vector<Outline>& outlines, TriMesh::VertexHandle v, const Eigen::Vector2d& q) {
    if (insideOutlines(outlines, q)) return;
    const OnOutline on = closestOnOutlines(outlines, q);
    if (on.distance <= tolerance_mm || !moveWithin(M, c, v.idx(), canvasDirection(view, on.point - q))) return;
    c.slideOn(v.idx(), view, on.point, on.a, on.b);
    ++moved;
  });
  M.update_normals();
  return moved;
}

}  // namespace sf
