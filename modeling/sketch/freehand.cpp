#include "sketch/freehand.h"

#include "sketch/outline.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// Turning angle above which the trace has a corner (radians): a drawn corner turns by 90° or
// so; a smooth curve drawn at this scale turns by a few degrees over the window.
constexpr double kCornerTurn = 40.0 * M_PI / 180.0;

// The trace's corners: at each point, the turn between the chords to the points `window` mm
// before and after it; every run of points above kCornerTurn is one corner, at its sharpest
// point. On open traces only points a window away from both ends count (a pen's lift hooks).
std::vector<size_t> sharpCorners(const Points& p, bool closed, double window) {
  const PolylineArclength a(p, closed);
  const size_t n = p.size();
  std::vector<double> turn(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!closed && (a.at(i) < window || a.at(i) > a.total() - window)) continue;
    const Eigen::Vector2d in = p[i] - a.pointAt(a.at(i) - window);
    const Eigen::Vector2d out = a.pointAt(a.at(i) + window) - p[i];
    turn[i] = std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out));
  }
  // Runs start after a point below the threshold; a closed trace entirely above it has none.
  const auto below = std::find_if(turn.begin(), turn.end(), [](double t) { return t <= kCornerTurn; });
  if (below == turn.end()) return {};
  const size_t start = static_cast<size_t>(below - turn.begin());
  std::vector<size_t> corners;
  size_t sharpest = n;
  for (size_t k = 1; k <= n; ++k) {
    const size_t i = (start + k) % n;
    if (turn[i] > kCornerTurn) {
      if (sharpest == n || turn[i] > turn[sharpest]) sharpest = i;
    } else if (sharpest != n) {
      corners.push_back(sharpest);
      sharpest = n;
    }
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

// Three passes of neighbour averaging; a run's ends stay, a closed loop has none.
void average(Points& p, bool loop) {
  const size_t n = p.size();
  for (int pass = 0; pass < 3; ++pass) {
    Points s = p;
    for (size_t i = 0; i < n; ++i) {
      if (!loop && (i == 0 || i + 1 == n)) continue;
      s[i] = 0.25 * p[(i + n - 1) % n] + 0.5 * p[i] + 0.25 * p[(i + 1) % n];
    }
    p = std::move(s);
  }
}

// Points every `spacing` along an open polyline from its first point; the last point is kept
// (replacing an emitted point less than half a spacing before it).
Points resample(const Points& p, double spacing) {
  Points out{p.front()};
  double carried = 0;  // length since the last emitted point
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const double length = (p[i + 1] - p[i]).norm();
    double at = spacing - carried;
    while (at <= length) {
      out.push_back(p[i] + (p[i + 1] - p[i]) * (at / length));
      at += spacing;
    }
    carried = length - (at - spacing);
  }
  if ((out.back() - p.back()).norm() > 1e-9) {
    if ((out.back() - p.back()).norm() < 0.5 * spacing && out.size() > 1) out.back() = p.back();
    else out.push_back(p.back());
  }
  return out;
}

// Douglas-Peucker: the fewest points that stay within `tolerance` of the polyline.
void simplify(const Points& p, size_t a, size_t b, double tolerance, std::vector<char>& keep) {
  if (b <= a + 1) return;
  const Eigen::Vector2d d = p[b] - p[a];
  const double len = d.norm();
  size_t worst = a;
  double worst_d = 0;
  for (size_t i = a + 1; i < b; ++i) {
    const Eigen::Vector2d q = p[i] - p[a];
    const double dist = len > 0 ? std::abs(d.x() * q.y() - d.y() * q.x()) / len : q.norm();
    if (dist > worst_d) worst_d = dist, worst = i;
  }
  if (worst_d <= tolerance) return;
  keep[worst] = 1;
  simplify(p, a, worst, tolerance, keep);
  simplify(p, worst, b, tolerance, keep);
}

}  // namespace

Points smoothFreehand(const Points& trace, bool closed, double spacing_mm) {
  Points p;
  for (const Eigen::Vector2d& q : trace)
    if (q.allFinite() && (p.empty() || (q - p.back()).norm() > 1e-9)) p.push_back(q);
  if (closed)
    while (p.size() > 1 && (p.back() - p.front()).norm() <= 1e-9) p.pop_back();
  if (p.size() < 3 || !(spacing_mm > 0)) return p;
  // The runs between corners (and ends) are smoothed and resampled each on its own, so a corner
  // stays where it was drawn instead of being rounded off over a few pixels: the rim of a boot
  // drawn in two views must stay level up to the corners for the views to agree.
  std::vector<size_t> cuts = sharpCorners(p, closed, 2 * spacing_mm);
  const bool loop = closed && cuts.empty();  // smoothed all round, before it is cut open
  if (loop) average(p, true);
  if (closed) {
    // From the first corner (or the first point) round to it again.
    const size_t first = cuts.empty() ? 0 : cuts.front();
    for (size_t& c : cuts) c -= first;
    std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
    p.push_back(p.front());
    if (cuts.empty()) cuts.push_back(0);
  } else {
    cuts.insert(cuts.begin(), 0);
  }
  cuts.push_back(p.size() - 1);
  Points out{p.front()}, kept{p.front()};
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    Points run(p.begin() + static_cast<std::ptrdiff_t>(cuts[k]), p.begin() + static_cast<std::ptrdiff_t>(cuts[k + 1]) + 1);
    if (!loop) average(run, false);
    const Points even = resample(run, spacing_mm);
    // Straight runs need no points in between: they only crowd the tessellation's constraints.
    const Points few = simplifyPolyline(even, 0.02 * spacing_mm);
    out.insert(out.end(), even.begin() + 1, even.end());
    kept.insert(kept.end(), few.begin() + 1, few.end());
  }
  if (closed) out.pop_back(), kept.pop_back();  // the first point again
  return kept.size() >= (closed ? 3u : 2u) ? kept : out;
}

Points simplifyPolyline(const Points& points, double tolerance_mm) {
  if (points.size() < 3) return points;
  std::vector<char> keep(points.size(), 0);
  keep.front() = keep.back() = 1;
  simplify(points, 0, points.size() - 1, tolerance_mm, keep);
  Points out;
  for (size_t i = 0; i < points.size(); ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

}  // namespace sf
