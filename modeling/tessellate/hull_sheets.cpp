#include "tessellate/hull_sheets.h"

#include "hull/symmetry_plane.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace sf {

StrokeChart::StrokeChart(const Sketch& sketch, View view, int stroke) : view_(view) {
  const Stroke& s = sketch.view(view).strokes.at(static_cast<size_t>(stroke));
  closed_ = s.closed;
  points_ = s.points;
  cumulative_.push_back(0);
  for (int k = 0; k < s.segmentCount(); ++k)
    cumulative_.push_back(cumulative_.back() + (s.segmentEnd(k) - s.segmentStart(k)).norm());
}

Eigen::Vector2d StrokeChart::toChart(const Eigen::Vector3d& world, int segment) const {
  const ViewFrame f = ViewFrame::of(view_);
  const Eigen::Vector2d a = points_[static_cast<size_t>(segment)];
  const Eigen::Vector2d b = points_[static_cast<size_t>(segment + 1) % points_.size()];
  const double len = (b - a).norm();
  const Eigen::Vector2d dir = len > 0 ? Eigen::Vector2d((b - a) / len) : Eigen::Vector2d(1, 0);
  return {cumulative_[static_cast<size_t>(segment)] + (f.toCanvas(world) - a).dot(dir), f.depthOf(world)};
}

int StrokeChart::segmentAt(double s) const {
  const int n = static_cast<int>(cumulative_.size()) - 1;
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end() - 1, s);
  int k = std::clamp(static_cast<int>(it - cumulative_.begin()) - 1, 0, n - 1);
  while (k < n - 1 && cumulative_[static_cast<size_t>(k) + 1] == cumulative_[static_cast<size_t>(k)]) ++k;  // skip zero-length segments
  return k;
}

Eigen::Vector3d StrokeChart::toWorld(const Eigen::Vector2d& sd) const {
  const int k = segmentAt(sd.x());
  const Eigen::Vector2d a = points_[static_cast<size_t>(k)];
  const Eigen::Vector2d b = points_[static_cast<size_t>(k + 1) % points_.size()];
  const double len = cumulative_[static_cast<size_t>(k) + 1] - cumulative_[static_cast<size_t>(k)];
  const Eigen::Vector2d uv = len > 0 ? Eigen::Vector2d(a + (b - a) * ((sd.x() - cumulative_[static_cast<size_t>(k)]) / len)) : a;
  return ViewFrame::of(view_).toWorld(uv, sd.y());
}

namespace {

// Two unit directions (segments, face normals) this close to parallel count as one: no corner,
// no crease.
constexpr double kCollinearCosine = 1.0 - 1e-12;

// True when both ends of the edge lie on one segment of a silhouette of a view whose walls
// neither neighbouring face lies on: the hull touches that wall along this edge only.
bool onOtherSilhouette(const Sketch& sketch, const ModelMesh& hull, TriMesh::EdgeHandle e) {
  const TriMesh& m = hull.mesh;
  const auto h = m.halfedge_handle(e, 0);
  const auto p = m.point(m.from_vertex_handle(h)), q = m.point(m.to_vertex_handle(h));
  const double tol = 1e-9 * std::max({1.0, p.max_abs(), q.max_abs()});
  auto faceOnView = [&](TriMesh::HalfedgeHandle hh, View v) {
    const auto f = m.face_handle(hh);
    if (!f.is_valid()) return false;
    const HullSource& s = hull.hullSource(f);
    for (int i = 0; i < s.count; ++i)
      if (s.segments[static_cast<size_t>(i)].view == v) return true;
    return false;
  };
  for (View v : kAllViews) {
    if (faceOnView(h, v) || faceOnView(m.opposite_halfedge_handle(h), v)) continue;
    const ViewFrame f = ViewFrame::of(v);
    const Eigen::Vector2d a2 = f.toCanvas({p[0], p[1], p[2]}), b2 = f.toCanvas({q[0], q[1], q[2]});
    for (const Stroke& s : sketch.view(v).strokes) {
      if (s.type != StrokeType::Silhouette) continue;
      for (int k = 0; k < s.segmentCount(); ++k) {
        const Eigen::Vector2d a = s.segmentStart(k), b = s.segmentEnd(k);
        const double len = (b - a).norm();
        if (len == 0) continue;
        const Eigen::Vector2d n(-(b - a).y() / len, (b - a).x() / len);
        auto on = [&](const Eigen::Vector2d& x) {
          const double t = (x - a).dot(b - a) / (len * len);
          return std::abs((x - a).dot(n)) <= tol && t >= -1e-12 && t <= 1 + 1e-12;
        };
        if (on(a2) && on(b2)) return true;
      }
    }
  }
  return false;
}

// The points of a silhouette stroke whose corner lines are kept: going along the stroke, each
// corner (its two segments not collinear, as the faces' crease test sees it) at least `spacing`
// of arclength past the last kept one (and, on a closed stroke, before its end, where the chart
// is cut anyway).
std::vector<char> keptCorners(const Sketch& sketch, View view, int stroke, double spacing) {
  const Stroke& s = sketch.view(view).strokes[static_cast<size_t>(stroke)];
  const StrokeChart chart(sketch, view, stroke);
  const int n = static_cast<int>(s.points.size());
  std::vector<char> kept(static_cast<size_t>(n), 0);
  auto direction = [&](int k) { return (s.segmentEnd(k) - s.segmentStart(k)).normalized(); };
  double last = 0;
  for (int k = 1; k < n && k < s.segmentCount(); ++k) {
    const double at = chart.segmentStartArclength(k);
    const bool corner = direction(k - 1).dot(direction(k)) < kCollinearCosine;
    if (corner && at - last >= spacing && (!s.closed || chart.length() - at >= spacing)) kept[static_cast<size_t>(k)] = 1, last = at;
  }
  return kept;
}

}  // namespace

HullSheets findSheets(const Sketch& sketch, const ModelMesh& hull, double corner_spacing_mm) {
  const TriMesh& m = hull.mesh;
  HullSheets out;
  out.sheet_of_face.assign(m.n_faces(), -1);
  out.break_edge.assign(m.n_edges(), 0);
  out.sheet_boundary.assign(m.n_edges(), 0);
  out.inside_line.assign(m.n_edges(), 0);
  auto key = [&](TriMesh::FaceHandle f) {
    const HullSource& s = hull.hullSource(f);
    if (s.count == 0) throw std::runtime_error("tessellation: a hull face has no source segment");
    return s.segments[0];
  };
  // Faces on segments 0 and n-1 of a closed stroke meet across the chart's cut.
  auto acrossCut = [&](const SegmentRef& a, const SegmentRef& b) {
    const Stroke& s = sketch.view(a.view).strokes[static_cast<size_t>(a.stroke)];
    const int last = s.segmentCount() - 1;
    return s.closed && last > 0 && ((a.segment == 0 && b.segment == last) || (a.segment == last && b.segment == 0));
  };
  // A symmetric design's hull is split along x = 0 (hull/symmetry_plane.h): each side is meshed
  // as its own sheets, and the x >= 0 half is mirrored onto the other (mirror_halves.h).
  const bool symmetric = sketch.symmetry == Symmetry::X;
  auto sameSheet = [&](TriMesh::FaceHandle f, TriMesh::FaceHandle g) {
    const SegmentRef a = key(f), b = key(g);
    return a.view == b.view && a.stroke == b.stroke && !acrossCut(a, b) &&
           (!symmetric || hull::sideOfSymmetryPlane(m, f) == hull::sideOfSymmetryPlane(m, g));
  };
  for (auto f : m.faces()) {
    if (out.sheet_of_face[f.idx()] >= 0) continue;
    Sheet sheet;
    sheet.view = key(f).view;
    sheet.stroke = key(f).stroke;
    const int id = static_cast<int>(out.sheets.size());
    std::vector<TriMesh::FaceHandle> stack{f};
    out.sheet_of_face[f.idx()] = id;
    while (!stack.empty()) {
      const auto g = stack.back();
      stack.pop_back();
      sheet.faces.push_back(g.idx());
      for (auto h : m.fh_range(g)) {
        const auto nb = m.opposite_face_handle(h);
        if (!nb.is_valid() || out.sheet_of_face[nb.idx()] >= 0 || !sameSheet(g, nb)) continue;
        out.sheet_of_face[nb.idx()] = id;
        stack.push_back(nb);
      }
    }
    out.sheets.push_back(std::move(sheet));
  }
  std::map<std::pair<View, int>, std::vector<char>> kept_corners;  // per silhouette stroke, per point
  for (auto e : m.edges()) {
    const auto f0 = m.face_handle(m.halfedge_handle(e, 0)), f1 = m.face_handle(m.halfedge_handle(e, 1));
    if (!f0.is_valid() || !f1.is_valid() || out.sheet_of_face[f0.idx()] != out.sheet_of_face[f1.idx()] ||
        !sameSheet(f0, f1)) {
      out.sheet_boundary[e.idx()] = 1;
      out.break_edge[e.idx()] = 1;
      continue;
    }
    const auto n0 = m.normal(f0), n1 = m.normal(f1);
    if ((n0 | n1) < kCollinearCosine) {  // a crease: the prism's corner line
      out.break_edge[e.idx()] = 1;
      const SegmentRef a = key(f0), b = key(f1);
      if (std::abs(a.segment - b.segment) == 1) {
        auto [it, fresh] = kept_corners.try_emplace({a.view, a.stroke});
        if (fresh) it->second = keptCorners(sketch, a.view, a.stroke, corner_spacing_mm);
        if (it->second[static_cast<size_t>(std::max(a.segment, b.segment))]) out.inside_line[e.idx()] = 1;
      }
    }
    if (onOtherSilhouette(sketch, hull, e)) out.inside_line[e.idx()] = out.break_edge[e.idx()] = 1;
  }
  return out;
}

}  // namespace sf
