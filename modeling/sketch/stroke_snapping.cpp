#include "sketch/stroke_snapping.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>

namespace sf {

bool snapExtent(std::vector<Eigen::Vector2d>& points, int axis, double lo, double hi, double tolerance_mm) {
  if (points.empty() || !(hi > lo)) return false;
  double a = points[0][axis], b = a;
  for (const auto& p : points) a = std::min(a, p[axis]), b = std::max(b, p[axis]);
  if (!(b > a) || std::abs(a - lo) > tolerance_mm || std::abs(b - hi) > tolerance_mm) return false;
  for (auto& p : points) p[axis] = lo + (p[axis] - a) * (hi - lo) / (b - a);
  for (auto& p : points) p[axis] = std::clamp(p[axis], lo, hi);  // the ends exactly, past rounding
  return true;
}

std::vector<PartnerExtent> partnerExtents(const Sketch& sketch, View view, StrokeType type) {
  std::vector<PartnerExtent> out;
  const ViewFrame mine = ViewFrame::of(view);
  for (View other : kAllViews) {
    if (other == view) continue;
    const int world = sharedAxis(view, other);
    const int a = mine.canvasCoordinate(world), b = ViewFrame::of(other).canvasCoordinate(world);
    PartnerExtent outline{viewName(other), a, 1e300, -1e300, {}};
    for (const Stroke& s : sketch.view(other).strokes) {
      if (s.type != type || !s.pair.empty() || s.points.empty()) continue;
      PartnerExtent e{s.id, a, 1e300, -1e300, {}};
      for (const auto& p : s.points) {
        e.lo = std::min(e.lo, p[b]), e.hi = std::max(e.hi, p[b]);
        e.vertices.push_back(p[b]);
      }
      if (type != StrokeType::Silhouette) out.push_back(e);
      outline.lo = std::min(outline.lo, e.lo), outline.hi = std::max(outline.hi, e.hi);
      outline.vertices.insert(outline.vertices.end(), e.vertices.begin(), e.vertices.end());
    }
    if (type == StrokeType::Silhouette && outline.lo <= outline.hi) out.push_back(std::move(outline));
  }
  return out;
}

int snapToPartners(std::vector<Eigen::Vector2d>& points, StrokeType type, const std::vector<PartnerExtent>& partners,
                   double tolerance_mm, double vertex_tolerance_mm) {
  if (points.empty()) return 0;
  const std::vector<Eigen::Vector2d> before = points;
  for (const PartnerExtent& e : partners)
    if (type == StrokeType::Silhouette) {
      snapExtent(points, e.canvas_axis, e.lo, e.hi, tolerance_mm);
      snapToCoordinates(points, e.canvas_axis, e.vertices, vertex_tolerance_mm);
    } else {
      for (Eigen::Vector2d* end : {&points.front(), &points.back()})
        for (double c : {e.lo, e.hi})
          if (std::abs((*end)[e.canvas_axis] - c) < tolerance_mm) (*end)[e.canvas_axis] = c;
    }
  int moved = 0;
  for (size_t i = 0; i < points.size(); ++i) moved += points[i] != before[i] ? 1 : 0;
  return moved;
}

int snapToCoordinates(std::vector<Eigen::Vector2d>& points, int axis, const std::vector<double>& coordinates,
                      double tolerance_mm) {
  if (coordinates.empty()) return 0;
  std::vector<double> sorted = coordinates;
  std::sort(sorted.begin(), sorted.end());
  int moved = 0;
  for (auto& p : points) {
    // The nearest coordinate: the first at or above p's, or the one before it.
    const auto above = std::lower_bound(sorted.begin(), sorted.end(), p[axis]);
    double nearest = above == sorted.end() ? sorted.back() : *above;
    if (above != sorted.begin() && p[axis] - *(above - 1) < std::abs(nearest - p[axis])) nearest = *(above - 1);
    if (nearest != p[axis] && std::abs(nearest - p[axis]) <= tolerance_mm) p[axis] = nearest, ++moved;
  }
  return moved;
}

namespace {

// Arclength along a polyline of a point on its segment i.
double arclengthAt(const std::vector<Eigen::Vector2d>& outline, const PolylineArclength& arc, const PolylinePoint& at) {
  return arc.at(static_cast<size_t>(at.segment)) + (at.point - outline[static_cast<size_t>(at.segment)]).norm();
}

// Whether s lies on the way forward (increasing arclength, wrapping at `length`) from a to b.
bool onTheWayForward(double a, double b, double s, double length) {
  auto ahead = [&](double x) { return std::fmod(x - a + 2 * length, length); };
  return ahead(s) <= ahead(b);
}

}  // namespace

std::optional<std::vector<Eigen::Vector2d>> followOutline(const std::vector<Eigen::Vector2d>& stroke,
                                                          const std::vector<Eigen::Vector2d>& outline, double tolerance_mm,
                                                          double end_reach_mm, const std::optional<AimedEnds>& aimed) {
  const size_t n = outline.size();
  if (stroke.size() < 2 || n < 3 || !(tolerance_mm > 0)) return std::nullopt;
  // Within the band everywhere, sampled finer than the tolerance: a straight chord across a
  // curve of the outline leaves it between its ends.
  for (size_t i = 0; i + 1 < stroke.size(); ++i) {
    const Eigen::Vector2d a = stroke[i], b = stroke[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(2 * (b - a).norm() / tolerance_mm)));
    for (int k = 0; k <= steps; ++k)
      if (distanceToPolyline(outline, true, a + (b - a) * (static_cast<double>(k) / steps)) > tolerance_mm) return std::nullopt;
  }
  const PolylineArclength arc(outline, true);
  const PolylinePoint first = nearestOnPolyline(outline, true, stroke.front()), last = nearestOnPolyline(outline, true, stroke.back());
  // The way round: the one passing the outline point nearest the stroke's middle.
  const PolylineArclength along(stroke, false);
  const Eigen::Vector2d middle = along.pointAt(along.total() / 2);
  const double a = arclengthAt(outline, arc, first), b = arclengthAt(outline, arc, last);
  const bool forward = onTheWayForward(a, b, arclengthAt(outline, arc, nearestOnPolyline(outline, true, middle)), arc.total());
  std::vector<Eigen::Vector2d> run{first.point};
  auto add = [&](const Eigen::Vector2d& p) {
    if ((p - run.back()).norm() > 1e-9) run.push_back(p);
  };
  const int m = static_cast<int>(n);
  if (forward) {
    // The outline's points after the first's segment start, up to the last's segment start.
    const int count = (last.segment - first.segment + m) % m + (a > b && first.segment == last.segment ? m : 0);
    for (int k = 1; k <= count; ++k) add(outline[static_cast<size_t>((first.segment + k) % m)]);
  } else {
    // Backward: the first's segment start, then down to the point after the last's segment start.
    const int count = (first.segment - last.segment + m) % m + (b > a && first.segment == last.segment ? m : 0);
    for (int k = 0; k < count; ++k) add(outline[static_cast<size_t>((first.segment - k + m) % m)]);
  }
  add(last.point);
  // Each end on the outline's nearer point of its segment's two when that is within the
  // tolerance: a run starting a hair from an outline point would give the mesher a sliver of a
  // segment to resolve (the replayed doctor bag's mesh grew from 9k to 24k vertices). An end that
  // stops within reach of a corner beyond it goes on to the corner: one stopping short of it
  // would leave the hull closed there.
  auto snapEnd = [&](Eigen::Vector2d& end, const PolylinePoint& at, bool beyond_is_start, const Eigen::Vector2d& aim) {
    const size_t p = static_cast<size_t>(at.segment), q = static_cast<size_t>((at.segment + 1) % m);
    const size_t beyond = beyond_is_start ? p : q;
    const double reach = std::min((outline[beyond] - at.point).norm(), (outline[beyond] - aim).norm());
    if (cornerAt(outline, beyond) && reach <= end_reach_mm) {
      end = outline[beyond];
      return;
    }
    const Eigen::Vector2d& nearer = (outline[p] - at.point).norm() <= (outline[q] - at.point).norm() ? outline[p] : outline[q];
    if ((nearer - at.point).norm() <= tolerance_mm) end = nearer;
  };
  snapEnd(run.front(), first, forward, aimed ? aimed->first : stroke.front());
  snapEnd(run.back(), last, !forward, aimed ? aimed->second : stroke.back());
  run.erase(std::unique(run.begin(), run.end(), [](const auto& x, const auto& y) { return (x - y).norm() <= 1e-9; }), run.end());
  if (run.size() < 2) return std::nullopt;
  return run;
}

std::optional<FollowedOutline> followOutlineAround(const std::vector<Eigen::Vector2d>& stroke,
                                                   const std::vector<Eigen::Vector2d>& outline, double tolerance_mm,
                                                   double end_reach_mm) {
  auto run = followOutline(stroke, outline, tolerance_mm, end_reach_mm, std::nullopt);
  if (!run) return std::nullopt;
  const bool round = (stroke.front() - stroke.back()).norm() <= end_reach_mm &&
                     PolylineArclength(stroke, false).total() > 0.5 * PolylineArclength(outline, true).total();
  if (round) return FollowedOutline{outline, true};
  return FollowedOutline{std::move(*run), false};
}

double snapEnds(std::vector<Eigen::Vector2d>& points, const std::vector<Stroke>& view_strokes, const std::vector<Outline>& region,
                double tolerance_mm) {
  if (points.size() < 2) return 0;
  double moved = 0;
  for (Eigen::Vector2d* end : {&points.front(), &points.back()}) {
    if (!region.empty() && !insideOutlines(region, *end)) continue;
    double best = tolerance_mm;
    Eigen::Vector2d onto = *end;
    for (const Stroke& t : view_strokes) {
      if (&t.points == &points || (t.type != StrokeType::Silhouette && t.type != StrokeType::Border) || t.points.size() < 2) continue;
      const Eigen::Vector2d c = closestPointOnPolyline(t.points, t.closed, *end);
      if ((c - *end).norm() <= best) best = (c - *end).norm(), onto = c;
    }
    if ((onto - *end).norm() <= 1e-9) continue;  // already on it: as drawn, bit for bit
    moved = std::max(moved, (onto - *end).norm());
    *end = onto;
  }
  return moved;
}

}  // namespace sf
