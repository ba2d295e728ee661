#include "sketch/outline.h"

#include "sketch/freehand.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<K::Point_2> toCgal(const std::vector<Eigen::Vector2d>& pts) {
  std::vector<K::Point_2> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.emplace_back(p.x(), p.y());
  return out;
}


}  // namespace

Outline Outline::fromStroke(const Stroke& stroke) {
  Outline o;
  const int n = static_cast<int>(stroke.points.size());
  for (int i = 0; i < n; ++i) {
    // Point i starts segment i; skip it when it repeats the point before (a zero-length segment).
    if (!o.points.empty() && stroke.points[i] == o.points.back()) {
      o.source_segment.back() = i;  // the non-degenerate segment now starts at point i
      continue;
    }
    o.points.push_back(stroke.points[i]);
    o.source_segment.push_back(i);
  }
  while (o.points.size() > 1 && o.points.back() == o.points.front()) {
    o.points.pop_back();
    o.source_segment.pop_back();
  }
  return o;
}

double signedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0;
  const size_t n = polygon.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool allCollinear(const std::vector<Eigen::Vector2d>& points) {
  const auto pts = toCgal(points);
  for (size_t i = 2; i < pts.size(); ++i)
    if (!CGAL::collinear(pts[0], pts[1], pts[i])) return false;
  return true;
}

bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon) {
  if (polygon.size() < 3) return false;
  const auto pts = toCgal(polygon);
  return CGAL::is_simple_2(pts.begin(), pts.end(), K());
}

std::optional<Eigen::Vector2d> whereNotSimple(const std::vector<Eigen::Vector2d>& polygon) {
  const size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  const auto pts = toCgal(polygon);
  std::vector<K::Segment_2> edges;
  for (size_t i = 0; i < n; ++i) edges.emplace_back(pts[i], pts[(i + 1) % n]);
  // Edges by their leftmost x: a pair can meet only while the second starts before the first ends.
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return edges[a].bbox().xmin() < edges[b].bbox().xmin(); });
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n && edges[order[b]].bbox().xmin() <= edges[order[a]].bbox().xmax(); ++b) {
      const size_t i = std::min(order[a], order[b]), j = std::max(order[a], order[b]);
      const K::Segment_2 &e = edges[i], &f = edges[j];
      if (!CGAL::do_overlap(e.bbox(), f.bbox()) || !CGAL::do_intersect(e, f)) continue;
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent) {
        const auto x = CGAL::intersection(e, f);
        if (const K::Point_2* p = boost::get<K::Point_2>(&*x)) return Eigen::Vector2d(p->x(), p->y());
        const K::Segment_2& along = boost::get<K::Segment_2>(*x);
        return Eigen::Vector2d(along.source().x(), along.source().y());
      }
      // Adjacent edges share a point; they meet elsewhere only when they fold back along each other.
      const K::Point_2 shared = j == i + 1 ? e.target() : e.source();
      const K::Point_2 from = j == i + 1 ? e.source() : e.target(), to = j == i + 1 ? f.target() : f.source();
      if (CGAL::collinear(from, shared, to) && !CGAL::collinear_are_strictly_ordered_along_line(from, shared, to))
        return Eigen::Vector2d(shared.x(), shared.y());
    }
  return isSimplePolygon(polygon) ? std::nullopt : std::optional(polygon.front());
}

Side locate(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q) {
  const auto pts = toCgal(polygon);
  switch (CGAL::bounded_side_2(pts.begin(), pts.end(), K::Point_2(q.x(), q.y()), K())) {
    case CGAL::ON_BOUNDED_SIDE: return Side::Inside;
    case CGAL::ON_BOUNDARY: return Side::Boundary;
    default: return Side::Outside;
  }
}

bool polylineMeetsRegion(const std::vector<Eigen::Vector2d>& polyline, bool closed,
                         const std::vector<Eigen::Vector2d>& polygon) {
  const auto poly = toCgal(polygon);
  const auto line = toCgal(polyline);
  for (const auto& p : line)
    if (CGAL::bounded_side_2(poly.begin(), poly.end(), p, K()) != CGAL::ON_UNBOUNDED_SIDE) return true;
  // No vertex inside: the polyline still meets the region if one of its segments crosses an edge.
  const size_t nl = closed ? line.size() : line.size() - 1;
  for (size_t i = 0; i < nl; ++i) {
    const K::Segment_2 s(line[i], line[(i + 1) % line.size()]);
    const auto sb = s.bbox();
    for (size_t j = 0; j < poly.size(); ++j) {
      const K::Segment_2 e(poly[j], poly[(j + 1) % poly.size()]);
      if (CGAL::do_overlap(sb, e.bbox()) && CGAL::do_intersect(s, e)) return true;
    }
  }
  return false;
}

std::optional<std::vector<Eigen::Vector2d>> clipToRegion(const std::vector<Eigen::Vector2d>& polyline,
                                                         const std::vector<Eigen::Vector2d>& polygon) {
  if (polyline.size() < 2 || polygon.size() < 3) return std::nullopt;
  const auto poly = toCgal(polygon);
  // Within rounding of the outline counts as on it: a piece's midpoint, constructed, may fall a
  // hair to either side of an edge the piece runs along.
  auto on = [&](const Eigen::Vector2d& q) {
    return CGAL::bounded_side_2(poly.begin(), poly.end(), K::Point_2(q.x(), q.y()), K()) != CGAL::ON_UNBOUNDED_SIDE ||
           distanceToPolyline(polygon, true, q) <= 1e-9;
  };
  // The polyline split at every crossing with (or overlap's end on) an edge.
  std::vector<Eigen::Vector2d> split{polyline.front()};
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const K::Segment_2 s(K::Point_2(a.x(), a.y()), K::Point_2(b.x(), b.y()));
    std::vector<double> at;
    for (size_t j = 0; j < poly.size(); ++j) {
      const K::Segment_2 e(poly[j], poly[(j + 1) % poly.size()]);
      if (!CGAL::do_overlap(s.bbox(), e.bbox()) || !CGAL::do_intersect(s, e)) continue;
      const auto x = CGAL::intersection(s, e);
      auto param = [&](const K::Point_2& p) {
        const Eigen::Vector2d q(p.x(), p.y());
        return std::clamp((q - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      };
      if (const K::Point_2* p = boost::get<K::Point_2>(&*x)) at.push_back(param(*p));
      else if (const K::Segment_2* o = boost::get<K::Segment_2>(&*x)) at.push_back(param(o->source())), at.push_back(param(o->target()));
    }
    std::sort(at.begin(), at.end());
    for (double t : at)
      if (t > 0 && t < 1) split.push_back(a + t * (b - a));
    split.push_back(b);
  }
  split.erase(std::unique(split.begin(), split.end(), [](const auto& x, const auto& y) { return (x - y).norm() <= 1e-12; }), split.end());
  int first = -1, last = -1;  // pieces [i, i + 1] on or inside
  for (size_t i = 0; i + 1 < split.size(); ++i)
    if (on(0.5 * (split[i] + split[i + 1]))) {
      if (first < 0) first = static_cast<int>(i);
      last = static_cast<int>(i);
    }
  if (first < 0) return std::nullopt;
  return std::vector<Eigen::Vector2d>(split.begin() + first, split.begin() + last + 2);
}

StrokePosition locateOnStroke(const Stroke& s, const Eigen::Vector2d& q) {
  StrokePosition best{0, std::numeric_limits<double>::infinity()};
  double run = 0;
  for (int k = 0; k < s.segmentCount(); ++k) {
    const Eigen::Vector2d a = s.segmentStart(k), b = s.segmentEnd(k);
    const double len = (b - a).norm();
    const double t = len > 0 ? std::clamp((q - a).dot(b - a) / (len * len), 0.0, 1.0) : 0.0;
    const double d = (a + t * (b - a) - q).norm();
    if (d < best.distance_mm) best = {run + t * len, d};
    run += len;
  }
  return best;
}

PolylinePoint nearestOnPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q) {
  const size_t n = polyline.size();
  if (n == 0) return {};
  if (n == 1) return {polyline[0], 0, (polyline[0] - q).norm()};
  PolylinePoint best{polyline[0], 0, std::numeric_limits<double>::infinity()};
  const size_t ns = closed ? n : n - 1;
  for (size_t i = 0; i < ns; ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[(i + 1) % n];
    const double len2 = (b - a).squaredNorm();
    const Eigen::Vector2d c = len2 > 0 ? Eigen::Vector2d(a + std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) * (b - a)) : a;
    if ((c - q).norm() < best.distance) best = {c, static_cast<int>(i), (c - q).norm()};
  }
  return best;
}

Eigen::Vector2d closestPointOnPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q) {
  return nearestOnPolyline(polyline, closed, q).point;
}

PolylineArclength::PolylineArclength(const std::vector<Eigen::Vector2d>& points, bool closed)
    : points_(points), closed_(closed), at_(points.size(), 0) {
  for (size_t i = 1; i < points.size(); ++i) at_[i] = at_[i - 1] + (points[i] - points[i - 1]).norm();
  if (!points.empty()) total_ = at_.back() + (closed ? (points.front() - points.back()).norm() : 0);
}

Eigen::Vector2d PolylineArclength::pointAt(double s) const {
  if (points_.empty()) return Eigen::Vector2d::Zero();
  if (!(total_ > 0)) return points_.front();
  s = closed_ ? s - total_ * std::floor(s / total_) : std::clamp(s, 0.0, total_);
  const size_t n = points_.size();
  // The segment i with at_[i] <= s < at_[i + 1] (zero-length segments are passed over).
  const size_t i = static_cast<size_t>(std::upper_bound(at_.begin(), at_.end(), s) - at_.begin()) - 1;
  if (!closed_ && i + 1 >= n) return points_.back();
  const Eigen::Vector2d &q0 = points_[i], &q1 = points_[(i + 1) % n];
  const double length = (i + 1 < n ? at_[i + 1] : total_) - at_[i];
  return length > 0 ? q0 + (q1 - q0) * ((s - at_[i]) / length) : q0;
}

double distanceToPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q) {
  return nearestOnPolyline(polyline, closed, q).distance;
}

std::vector<Outline> silhouetteOutlines(const Sketch& sketch, View view) {
  std::vector<Outline> out;
  for (const Stroke& s : sketch.view(view).strokes)
    if (s.type == StrokeType::Silhouette) out.push_back(Outline::fromStroke(s));
  return out;
}

bool insideOutlines(const std::vector<Outline>& outlines, const Eigen::Vector2d& q) {
  int inside = 0;
  for (const Outline& o : outlines) inside += locate(o.points, q) != Side::Outside ? 1 : 0;
  return inside % 2 == 1;
}

OutlinePoint nearestOnOutlines(const std::vector<Outline>& outlines, const Eigen::Vector2d& q) {
  OutlinePoint best;
  for (size_t i = 0; i < outlines.size(); ++i) {
    const PolylinePoint p = nearestOnPolyline(outlines[i].points, true, q);
    if (p.distance < best.at.distance) best = {static_cast<int>(i), p};
  }
  return best;
}

bool cornerAt(const std::vector<Eigen::Vector2d>& closed, size_t i) {
  const size_t n = closed.size();
  return n >= 3 && turnAt(closed[(i + n - 1) % n], closed[i], closed[(i + 1) % n]) > kCornerTurn;
}

}  // namespace sf
