#include "hull/border_trim.h"

#include "hull/visual_hull.h"

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <algorithm>
#include <cmath>

namespace sf::hull {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

enum class Where { Inside, Boundary, Outside };

Where locateInRegion(const ViewRegion& region, const EK::Point_2& q) {
  int inside = 0;
  for (const RegionOutline& r : region.outlines) {
    switch (CGAL::bounded_side_2(r.polygon.begin(), r.polygon.end(), q, EK())) {
      case CGAL::ON_BOUNDARY: return Where::Boundary;
      case CGAL::ON_BOUNDED_SIDE: ++inside; break;
      default: break;
    }
  }
  return inside % 2 == 1 ? Where::Inside : Where::Outside;
}

// Outline segments (as stroke segments) that the border runs along for at least half their
// length, each with the part the border covers: up to each of the border's ends that stops on the
// segment more than kBorderOnOutline_mm short of its corner (a clutch's zip ending before the
// top edge does). `clips` gets those ends, on the segment, with the segment.
using Clip = std::pair<EK::Point_2, EK::Segment_2>;
void collectCoveredSegments(const Stroke& border, const ViewRegion& region, BorderCuts& cuts, std::vector<Clip>& clips) {
  for (const RegionOutline& r : region.outlines) {
    const int n = r.outline.size();
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d a = r.outline.point(k), b = r.outline.next(k);
      const int samples = std::max(8, static_cast<int>(std::ceil((b - a).norm() / 0.5)));
      int near = 0;
      for (int s = 0; s < samples; ++s) {
        const Eigen::Vector2d q = a + (b - a) * ((s + 0.5) / samples);
        if (distanceToPolyline(border.points, border.closed, q) <= kBorderOnOutline_mm) ++near;
      }
      if (2 * near < samples) continue;
      const EK::Segment_2 whole(EK::Point_2(a.x(), a.y()), EK::Point_2(b.x(), b.y()));
      EK::Segment_2 part = whole;
      const double length = (b - a).norm();
      auto along = [&](const Eigen::Vector2d& q) { return (q - a).dot(b - a) / length; };
      for (int end = 0; end < 2 && !border.closed; ++end) {
        const size_t i = end == 0 ? 0 : border.points.size() - 1, inner = end == 0 ? 1 : border.points.size() - 2;
        const Eigen::Vector2d q = border.points[i];
        const double t = along(q);
        if (t <= kBorderOnOutline_mm || t >= length - kBorderOnOutline_mm ||
            distanceToPolyline({a, b}, false, q) > kBorderOnOutline_mm)
          continue;
        const EK::Point_2 clip = whole.supporting_line().projection(EK::Point_2(q.x(), q.y()));
        // The border goes on from its end toward the segment's target or toward its source.
        part = along(border.points[inner]) > t ? EK::Segment_2(clip, part.target()) : EK::Segment_2(part.source(), clip);
        clips.emplace_back(clip, whole);
      }
      cuts.covered.push_back({{region.view, r.stroke, r.outline.source_segment[static_cast<size_t>(k)]}, region.view, part});
    }
  }
}

// The border's points split at every crossing with an outline, exact.
std::vector<EK::Point_2> splitAtOutline(const Stroke& border, const ViewRegion& region) {
  std::vector<EK::Point_2> pts;
  for (const auto& p : border.points) pts.emplace_back(p.x(), p.y());
  if (border.closed) pts.push_back(pts.front());
  std::vector<EK::Point_2> out{pts.front()};
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const EK::Segment_2 s(pts[i], pts[i + 1]);
    std::vector<EK::Point_2> hits;
    for (const RegionOutline& r : region.outlines) {
      const size_t m = r.polygon.size();
      for (size_t k = 0; k < m; ++k) {
        const EK::Segment_2 e(r.polygon[k], r.polygon[(k + 1) % m]);
        if (!CGAL::do_overlap(s.bbox(), e.bbox()) || !CGAL::do_intersect(s, e)) continue;
        const auto x = CGAL::intersection(s, e);
        if (const EK::Point_2* p = boost::get<EK::Point_2>(&*x)) hits.push_back(*p);
        else if (const EK::Segment_2* o = boost::get<EK::Segment_2>(&*x)) {
          hits.push_back(o->source());
          hits.push_back(o->target());
        }
      }
    }
    std::sort(hits.begin(), hits.end(), [&](const EK::Point_2& a, const EK::Point_2& b) {
      return CGAL::has_smaller_distance_to_point(pts[i], a, b);
    });
    for (const auto& h : hits)
      if (h != out.back()) out.push_back(h);
    if (pts[i + 1] != out.back()) out.push_back(pts[i + 1]);
  }
  return out;
}

// The outline edge (index into r.polygon) holding q, or -1.
int edgeHolding(const RegionOutline& r, const EK::Point_2& q) {
  const size_t m = r.polygon.size();
  for (size_t k = 0; k < m; ++k) {
    const EK::Segment_2 e(r.polygon[k], r.polygon[(k + 1) % m]);
    if (e.has_on(q)) return static_cast<int>(k);
  }
  return -1;
}

void pushDistinct(ExactPolygon& poly, const EK::Point_2& p) {
  if (poly.empty() || poly.back() != p) poly.push_back(p);
}

// The two polygons into which the run (from one point on outline r to another) splits r's region:
// the run followed by r walked forward, or walked backward, from the run's end to its start.
std::array<ExactPolygon, 2> splitRegion(const RegionOutline& r, const std::vector<EK::Point_2>& run) {
  const int m = static_cast<int>(r.polygon.size());
  const EK::Point_2 &qs = run.front(), &qe = run.back();
  const int ks = edgeHolding(r, qs), ke = edgeHolding(r, qe);
  std::array<ExactPolygon, 2> sides;
  for (auto& side : sides)
    for (const auto& p : run) pushDistinct(side, p);
  // Forward from qe along edge ke: reaches qs first if both lie on the same edge with qs ahead.
  const bool qs_ahead = ks == ke && CGAL::has_smaller_distance_to_point(r.polygon[ke], qe, qs);
  if (!qs_ahead)
    for (int k = (ke + 1) % m;; k = (k + 1) % m) {
      pushDistinct(sides[0], r.polygon[k]);
      if (k == ks) break;
    }
  // Backward from qe: the points before it along the outline, down to the one after qs.
  const bool qs_behind = ks == ke && !qs_ahead;
  if (!qs_behind)
    for (int k = ke;; k = (k - 1 + m) % m) {
      pushDistinct(sides[1], r.polygon[k]);
      if (k == (ks + 1) % m) break;
    }
  for (auto& side : sides)
    if (side.size() > 1 && side.back() == side.front()) side.pop_back();
  return sides;
}

EK::FT absArea(const ExactPolygon& p) {
  if (p.size() < 3) return 0;
  const EK::FT a = CGAL::polygon_area_2(p.begin(), p.end(), EK());
  return a < 0 ? -a : a;
}

// The extrusion of a canvas polyline over the depth range [d0, d1], as an open triangulated strip.
ExactMesh strip(const std::vector<EK::Point_2>& pts, const ViewFrame& frame, double d0, double d1) {
  ExactMesh m;
  std::vector<ExactMesh::Vertex_index> lo, hi;
  for (const auto& p : pts) {
    lo.push_back(m.add_vertex(toWorld(frame, p, d0)));
    hi.push_back(m.add_vertex(toWorld(frame, p, d1)));
  }
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    m.add_face(lo[k], lo[k + 1], hi[k + 1]);
    m.add_face(lo[k], hi[k + 1], hi[k]);
  }
  return m;
}

EK::Point_2 reachingOut(const EK::Point_2& from, double dx, double dy, double reach_mm) {
  const double len = std::hypot(dx, dy);
  return EK::Point_2(from.x() + dx / len * reach_mm, from.y() + dy / len * reach_mm);
}

// The extrusion of a run, reaching a little beyond the outline at both ends so it cuts the hull
// walls cleanly.
ExactMesh fence(const std::vector<EK::Point_2>& run, const ViewFrame& frame, double d0, double d1, double reach_mm) {
  auto extend = [&](const EK::Point_2& end, const EK::Point_2& inner) {
    return reachingOut(end, CGAL::to_double(end.x() - inner.x()), CGAL::to_double(end.y() - inner.y()), reach_mm);
  };
  std::vector<EK::Point_2> pts = run;
  pts.insert(pts.begin(), extend(run.front(), run[1]));
  pts.push_back(extend(run.back(), run[run.size() - 2]));
  return strip(pts, frame, d0, d1);
}

// A strip from a point on an outline segment outward, off the hull but for its inner edge: cut
// along it, the segment's wall ends where the border does, and the hull is not touched elsewhere.
ExactMesh endFence(const EK::Point_2& at, const EK::Segment_2& segment, const ViewRegion& region, const ViewFrame& frame,
                   double d0, double d1, double reach_mm) {
  const double dx = CGAL::to_double(segment.target().x() - segment.source().x()),
               dy = CGAL::to_double(segment.target().y() - segment.source().y());
  EK::Point_2 out = reachingOut(at, -dy, dx, reach_mm);
  if (locateInRegion(region, out) != Where::Outside) out = reachingOut(at, dy, -dx, reach_mm);
  return strip({at, out}, frame, d0, d1);
}

}  // namespace

BorderCuts cutAlongBorders(ExactMesh& hull, const Sketch& sketch, const std::array<ViewRegion, 3>& regions,
                           const std::array<std::array<double, 2>, 3>& depth_range, Diagnostics& diag) {
  BorderCuts cuts;
  for (View v : kAllViews) {
    const ViewRegion& region = regions[static_cast<size_t>(v)];
    const ViewFrame frame = ViewFrame::of(v);
    const auto [d0, d1] = depth_range[static_cast<size_t>(frame.depth_axis)];
    for (const Stroke& border : sketch.view(v).strokes) {
      if (border.type != StrokeType::Border) continue;
      if (region.empty()) {
        diag.warning(Code::BorderEnclosesNothing,
                     std::string("Border '") + border.id + "' is in the " + viewName(v) +
                         " view, which has no silhouette; it trims nothing.",
                     border.id);
        continue;
      }
      const size_t covered_before = cuts.covered.size(), sides_before = cuts.removed_sides.size();
      std::vector<Clip> clips;
      collectCoveredSegments(border, region, cuts, clips);
      const double reach = 1e-3 + 1e-6 * (d1 - d0);
      for (const auto& [at, segment] : clips) {
        ExactMesh f = endFence(at, segment, region, frame, d0, d1, reach);
        PMP::corefine(hull, f);
      }

      // Runs of the border strictly inside the silhouette, from outline to outline.
      const auto pts = splitAtOutline(border, region);
      std::vector<EK::Point_2> run;
      auto finishRun = [&]() {
        if (run.size() >= 2 && locateInRegion(region, run.front()) == Where::Boundary &&
            locateInRegion(region, run.back()) == Where::Boundary) {
          for (const RegionOutline& r : region.outlines) {
            if (edgeHolding(r, run.front()) < 0 || edgeHolding(r, run.back()) < 0) continue;
            auto sides = splitRegion(r, run);
            const EK::FT a0 = absArea(sides[0]), a1 = absArea(sides[1]);
            cuts.removed_sides.push_back({v, a0 <= a1 ? sides[0] : sides[1], border.id});
            auto f = fence(run, frame, d0, d1, reach);
            PMP::corefine(hull, f);
            break;
          }
        }
        run.clear();
      };
      for (size_t i = 0; i + 1 < pts.size(); ++i) {
        const EK::Point_2 mid = CGAL::midpoint(pts[i], pts[i + 1]);
        if (locateInRegion(region, mid) == Where::Inside) {
          if (run.empty()) run.push_back(pts[i]);
          run.push_back(pts[i + 1]);
        } else {
          finishRun();
        }
      }
      finishRun();
      if (cuts.covered.size() == covered_before && cuts.removed_sides.size() == sides_before)
        diag.warning(Code::BorderEnclosesNothing,
                     std::string("Border '") + border.id + "' in the " + viewName(v) +
                         " view neither runs along the silhouette nor crosses it from edge to edge, so it removes no "
                         "part of the hull; extend it to the outline to open the surface there.",
                     border.id);
    }
  }
  return cuts;
}

bool isTrimmed(const ExactMesh& hull, ExactMesh::Face_index f, const HullSource& source, const BorderCuts& cuts) {
  std::array<EK::Point_3, 3> p;
  int i = 0;
  for (auto v : CGAL::vertices_around_face(hull.halfedge(f), hull)) p[static_cast<size_t>(i++)] = hull.point(v);
  const EK::Point_3 c = CGAL::centroid(p[0], p[1], p[2]);
  // A face on a covered segment's wall projects on the segment, its centroid too.
  for (const BorderCuts::Covered& s : cuts.covered)
    if (source.contains(s.segment) && s.part.has_on(toCanvas(ViewFrame::of(s.view), c))) return true;
  for (const auto& side : cuts.removed_sides) {
    const EK::Point_2 q = toCanvas(ViewFrame::of(side.view), c);
    if (CGAL::bounded_side_2(side.polygon.begin(), side.polygon.end(), q, EK()) != CGAL::ON_UNBOUNDED_SIDE) return true;
  }
  return false;
}

bool isCutAlong(const ExactMesh& hull, ExactMesh::Edge_index e, const BorderCuts& cuts) {
  const auto h = hull.halfedge(e);
  for (const BorderCuts::Covered& s : cuts.covered) {
    const ViewFrame frame = ViewFrame::of(s.view);
    const EK::Point_2 a = toCanvas(frame, hull.point(hull.source(h))), b = toCanvas(frame, hull.point(hull.target(h)));
    // The boxes are the coordinates' interval approximations (never too small): most edges are
    // nowhere near the part, and the exact test is for the rest.
    const CGAL::Bbox_2 box = s.part.bbox();
    if (!CGAL::do_overlap(a.bbox(), box) || !CGAL::do_overlap(b.bbox(), box)) continue;
    if (a != b && s.part.has_on(a) && s.part.has_on(b)) return true;
  }
  return false;
}

}  // namespace sf::hull
