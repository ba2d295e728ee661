#include "tessellate/crease_seams.h"

#include "sketch/outline.h"
#include "sketch/outline_seams.h"
#include "sketch/view_frame.h"
#include "tessellate/outline_wall.h"

#include <algorithm>
#include <set>

namespace sf {
namespace {

Eigen::Vector3d midpoint(const TriMesh& m, TriMesh::EdgeHandle e) {
  const auto h = m.halfedge_handle(e, 0);
  return 0.5 * (toEigen(m.point(m.from_vertex_handle(h))) + toEigen(m.point(m.to_vertex_handle(h))));
}

// Whether a crease edge is its wall's edge toward the view's viewer. In the wall face's own
// unrolled chart (arclength along its outline segment, depth) the crease is a line and the face
// lies on one side of it: the deeper side (away from the viewer) makes the edge the near one. A
// face's corners along a curving crease may all lie at about one depth, so the side is read at
// the third corner's arclength, not from the depths alone.
bool nearEdge(const TriMesh& m, TriMesh::HalfedgeHandle h, const Eigen::Vector2d& tangent, const ViewFrame& frame) {
  const Eigen::Vector3d a = toEigen(m.point(m.from_vertex_handle(h))), b = toEigen(m.point(m.to_vertex_handle(h)));
  const Eigen::Vector3d c = toEigen(m.point(m.to_vertex_handle(m.next_halfedge_handle(h))));
  auto chart = [&](const Eigen::Vector3d& p) { return Eigen::Vector2d(frame.toCanvas(p).dot(tangent), frame.depthOf(p)); };
  const Eigen::Vector2d ca = chart(a), cb = chart(b), cc = chart(c);
  const double toward = frame.towardViewer()[frame.depth_axis];
  double wall_depth_side;  // > 0: the face lies deeper than the crease
  if (std::abs(cb.x() - ca.x()) > 1e-9 * (cb - ca).norm())
    wall_depth_side = cc.y() - (ca.y() + (cb.y() - ca.y()) * (cc.x() - ca.x()) / (cb.x() - ca.x()));
  else
    wall_depth_side = cc.y() - 0.5 * (ca.y() + cb.y());  // a crease along the depth: no side to speak of
  return wall_depth_side * toward < 0;
}

// The run's creases (OutlineWall::creases), near or far (nearEdge).
void wallCreases(const ModelMesh& hull, const OutlineWall& wall, const Stroke& outline, View view, std::vector<int>& near,
                 std::vector<int>& far) {
  const TriMesh& m = hull.mesh;
  const ViewFrame frame = ViewFrame::of(view);
  for (const auto h : wall.creases()) {
    const int segment = wall.segmentOf(m.face_handle(h));
    const Eigen::Vector2d tangent = (outline.segmentEnd(segment) - outline.segmentStart(segment)).normalized();
    (nearEdge(m, h, tangent, frame) ? near : far).push_back(m.edge_handle(h).idx());
  }
}

// Where the run's wall has no face: the edges whose ends both project onto a covered segment (the
// hull touches the extrusion along them), on no face of the outline's prism.
std::vector<int> touchLine(const ModelMesh& hull, const OutlineWall& wall, View view, const Stroke& outline, const OutlineRun& run) {
  const TriMesh& m = hull.mesh;
  const ViewFrame frame = ViewFrame::of(view);
  std::vector<int> out;
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    if (m.is_boundary(e) || wall.onOutline(m.face_handle(h)) || wall.onOutline(m.opposite_face_handle(h))) continue;
    const Eigen::Vector3d p = toEigen(m.point(m.from_vertex_handle(h))), q = toEigen(m.point(m.to_vertex_handle(h)));
    const double tol = 1e-9 * std::max({1.0, p.cwiseAbs().maxCoeff(), q.cwiseAbs().maxCoeff()});
    const Eigen::Vector2d a = frame.toCanvas(p), b = frame.toCanvas(q);
    if ((a - b).norm() <= tol) continue;
    for (int k : run.segments) {
      const Eigen::Vector2d s0 = outline.segmentStart(k), s1 = outline.segmentEnd(k);
      auto on = [&](const Eigen::Vector2d& q) {
        const double t = std::clamp((q - s0).dot(s1 - s0) / std::max((s1 - s0).squaredNorm(), 1e-300), 0.0, 1.0);
        return (s0 + t * (s1 - s0) - q).norm() <= tol;
      };
      if (on(a) && on(b)) {
        out.push_back(e.idx());
        break;
      }
    }
  }
  return out;
}

// Mean distance (partner canvas mm) of the crease's edge midpoints from the partner stroke.
double distanceFromPartner(const TriMesh& m, const std::vector<int>& edges, const Stroke& partner, View partner_view) {
  const ViewFrame frame = ViewFrame::of(partner_view);
  double sum = 0;
  for (int e : edges) sum += distanceToPolyline(partner.points, partner.closed, frame.toCanvas(midpoint(m, TriMesh::EdgeHandle(e))));
  return edges.empty() ? 1e300 : sum / static_cast<double>(edges.size());
}

}  // namespace

std::vector<CreaseSeam> findCreaseSeams(const Sketch& sketch, const ModelMesh& hull, Diagnostics& diag) {
  const TriMesh& m = hull.mesh;
  std::vector<CreaseSeam> out;
  std::set<std::pair<int, int>> done;  // (view, stroke) of the seams handled, partners included
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[static_cast<size_t>(i)];
      if (s.type != StrokeType::Seam || done.count({static_cast<int>(v), i})) continue;
      const SeamAlongOutlines along = seamAlongOutlines(sketch, v, s);
      if (!along.alongOutline()) continue;
      const StrokeRef partner = s.pair.empty() ? StrokeRef{} : findStroke(sketch, s.pair).value_or(StrokeRef{});
      done.insert({static_cast<int>(v), i});
      if (partner.valid()) done.insert({static_cast<int>(partner.view), partner.stroke});
      std::vector<int> near, far;
      for (const OutlineRun& run : along.runs) {
        const OutlineWall wall(hull, v, run.outline, run.segments);
        std::vector<int> run_near, run_far;
        wallCreases(hull, wall, strokes[static_cast<size_t>(run.outline)], v, run_near, run_far);
        if (run_near.empty() && run_far.empty()) run_near = touchLine(hull, wall, v, strokes[static_cast<size_t>(run.outline)], run);
        near.insert(near.end(), run_near.begin(), run_near.end());
        far.insert(far.end(), run_far.begin(), run_far.end());
      }
      if (partner.valid() && !near.empty() && !far.empty()) {
        const Stroke& p = strokeAt(sketch, partner);
        (distanceFromPartner(m, near, p, partner.view) <= distanceFromPartner(m, far, p, partner.view) ? far : near).clear();
      }
      if (near.empty() && far.empty()) {
        diag.warning(Code::SeamSeparatesNothing,
                     "The seam '" + s.id + "' runs along the " + viewName(v) +
                         " outline, but no wall of another view meets the wall it runs along there, so it separates nothing; "
                         "draw it where two walls of the model meet, or off the outline.",
                     s.id);
        continue;
      }
      if (!near.empty()) out.push_back({{v, i}, partner, CreaseSide::Near, std::move(near)});
      if (!far.empty()) out.push_back({{v, i}, partner, CreaseSide::Far, std::move(far)});
    }
  }
  return out;
}

}  // namespace sf
