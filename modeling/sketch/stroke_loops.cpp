#include "sketch/stroke_loops.h"

#include "sketch/outline.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sf {
namespace {

double cross(const Eigen::Vector2d& v, const Eigen::Vector2d& w) { return v.x() * w.y() - v.y() * w.x(); }

// Where segments ab and cd cross inside both (not at an end, not along each other).
std::optional<Eigen::Vector2d> crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                        const Eigen::Vector2d& d) {
  const Eigen::Vector2d r = b - a, s = d - c;
  const double den = cross(r, s);
  if (den == 0) return std::nullopt;
  const double t = cross(c - a, s) / den, u = cross(c - a, r) / den;
  if (t <= 0 || t >= 1 || u <= 0 || u >= 1) return std::nullopt;
  return a + t * r;
}

}  // namespace

int joinLoopEnds(std::vector<Eigen::Vector2d>& points, double tolerance_mm, double reach_mm) {
  if (points.size() < 5) return 0;
  // The start: points 0..h, at most reach_mm of the stroke (one segment at least).
  size_t h = 1;
  for (double length = (points[1] - points[0]).norm(); h + 1 < points.size() && length + (points[h + 1] - points[h]).norm() <= reach_mm; ++h)
    length += (points[h + 1] - points[h]).norm();
  const std::vector<Eigen::Vector2d> start(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(h + 1));
  const PolylineArclength along(start, false);
  const size_t n = points.size();
  // Running on along the start, the same way, past its first point.
  while (points.size() > h + 3) {
    const Eigen::Vector2d& q = points.back();
    const PolylinePoint at = nearestOnPolyline(start, false, q);
    const size_t k = static_cast<size_t>(at.segment);
    const double s = along.at(k) + (at.point - start[k]).norm();
    if (at.distance > tolerance_mm || s <= 0 || (q - points[points.size() - 2]).dot(start[k + 1] - start[k]) <= 0) break;
    points.pop_back();
  }
  // Crossing the start: the loop runs from the crossing to the end's segment that crosses it
  // (the end's segments: those ending within reach_mm of its last point).
  double after = 0;  // from the end of segment k to the last point
  for (size_t k = points.size() - 2; k > h + 1 && after <= reach_mm; after += (points[k + 1] - points[k]).norm(), --k)
    for (size_t m = 0; m < h; ++m)
      if (const auto x = crossing(points[m], points[m + 1], points[k], points[k + 1])) {
        std::vector<Eigen::Vector2d> loop{*x};
        loop.insert(loop.end(), points.begin() + static_cast<std::ptrdiff_t>(m + 1), points.begin() + static_cast<std::ptrdiff_t>(k + 1));
        points = std::move(loop);
        return static_cast<int>(n - points.size());
      }
  return static_cast<int>(n - points.size());
}

int cutSmallLoops(std::vector<Eigen::Vector2d>& points, bool closed, double max_width_mm) {
  // A loop that fits max_width_mm is at most about a circle's round of that width long.
  const double max_length = M_PI * max_width_mm;
  int cut = 0;
  for (size_t i = 0; i + 2 < points.size();) {
    const size_t segments = closed ? points.size() : points.size() - 1;
    bool cut_here = false;
    double length = 0;  // from point i + 1 to point j
    for (size_t j = i + 2; j < segments && length <= max_length && !cut_here; ++j) {
      length += (points[j] - points[j - 1]).norm();
      if (closed && i == 0 && j + 1 == segments) break;  // the closing segment meets segment 0 at point 0
      const auto x = crossing(points[i], points[i + 1], points[j], points[(j + 1) % points.size()]);
      if (!x) continue;
      Eigen::AlignedBox2d box(*x);
      for (size_t k = i + 1; k <= j; ++k) box.extend(points[k]);
      if (box.diagonal().norm() > max_width_mm || points.size() - (j - i) + 1 < (closed ? 3u : 2u)) continue;
      points.erase(points.begin() + static_cast<std::ptrdiff_t>(i + 1), points.begin() + static_cast<std::ptrdiff_t>(j + 1));
      points.insert(points.begin() + static_cast<std::ptrdiff_t>(i + 1), *x);
      ++cut;
      cut_here = true;  // segment i now ends at the crossing: look along it again
    }
    if (!cut_here) ++i;
  }
  return cut;
}

}  // namespace sf
