#include "sketch/freehand.h"

#include "sketch/outline.h"

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

using Points = std::vector<Eigen::Vector2d>;

// The trace's corners: at each point, the turn between the chords to the points `window` mm
// before and after it; every run of points above kCornerTurn is one corner, at its sharpest
// point. Two consecutive points more than two windows apart (their windows cannot overlap) are
// in different runs: a rectangle drawn from a corner and closed on release has a corner at each
// end of its closing chord. On open traces only points a window away from both ends count (a
// pen's lift hooks).
std::vector<size_t> sharpCorners(const Points& p, bool closed, double window) {
  const PolylineArclength a(p, closed);
  const size_t n = p.size();
  std::vector<double> turn(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!closed && (a.at(i) < window || a.at(i) > a.total() - window)) continue;
    turn[i] = turnAt(a.pointAt(a.at(i) - window), p[i], a.pointAt(a.at(i) + window));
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
      if (sharpest != n && (p[i] - p[(i + n - 1) % n]).norm() > 2 * window) corners.push_back(sharpest), sharpest = n;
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

// A polyline cut at its corners (indices into p, ascending) into runs, each holding both its
// ends: a closed one from its first corner (or point 0) round to it again, an open one from its
// first point to its last.
std::vector<Points> runsBetweenCorners(Points p, bool closed, std::vector<size_t> corners) {
  if (closed) {
    const size_t first = corners.empty() ? 0 : corners.front();
    for (size_t& c : corners) c -= first;
    std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(first), p.end());
    p.push_back(p.front());
    if (corners.empty()) corners.push_back(0);
  } else {
    corners.insert(corners.begin(), 0);
  }
  corners.push_back(p.size() - 1);
  std::vector<Points> runs;
  for (size_t k = 0; k + 1 < corners.size(); ++k)
    runs.emplace_back(p.begin() + static_cast<std::ptrdiff_t>(corners[k]), p.begin() + static_cast<std::ptrdiff_t>(corners[k + 1]) + 1);
  return runs;
}

// Runs end to end (each one's first point is the previous one's last); a closed polyline's
// last point, its first again, is left out.
Points joinRuns(const std::vector<Points>& runs, bool closed) {
  Points out{runs.front().front()};
  for (const Points& run : runs) out.insert(out.end(), run.begin() + 1, run.end());
  if (closed) out.pop_back();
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

// The curve through a run of control points, from the first to the last, sampled about every
// `spacing`: cubic Hermite spans whose tangent at each point runs along the chord between its
// two neighbours (so the longer of its segments sets it: a straight run meeting a rounded corner
// stays straight, and the short spans of the corner take the turn; the centripetal Catmull-Rom
// curve bowed a bag's 290 mm bottom by 2.4 mm there), of the span's own length (so no span loops
// or overshoots). `cyclic`: the run closes on itself (first = last point); an open run's ends
// leave along their segments.
Points hermiteRun(const Points& r, bool cyclic, double spacing) {
  const size_t m = r.size() - 1;
  std::vector<Eigen::Vector2d> tangent(m + 1);
  for (size_t i = 0; i <= m; ++i) {
    const Eigen::Vector2d before = i > 0 ? r[i - 1] : cyclic ? r[m - 1] : r[0];
    const Eigen::Vector2d after = i < m ? r[i + 1] : cyclic ? r[1] : r[m];
    const Eigen::Vector2d chord = after - before;
    tangent[i] = chord.norm() > 0 ? Eigen::Vector2d(chord.normalized()) : Eigen::Vector2d::Zero();
  }
  Points out{r.front()};
  for (size_t i = 0; i < m; ++i) {
    const double length = (r[i + 1] - r[i]).norm();
    const Eigen::Vector2d t0 = length * tangent[i], t1 = length * tangent[i + 1];
    const int samples = std::max(1, static_cast<int>(std::ceil(length / spacing)));
    for (int k = 1; k < samples; ++k) {
      const double t = static_cast<double>(k) / samples, t2 = t * t, t3 = t2 * t;
      out.push_back((2 * t3 - 3 * t2 + 1) * r[i] + (t3 - 2 * t2 + t) * t0 + (-2 * t3 + 3 * t2) * r[i + 1] + (t3 - t2) * t1);
    }
    out.push_back(r[i + 1]);
  }
  return out;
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
  std::vector<Points> even, few;
  for (Points& run : runsBetweenCorners(std::move(p), closed, std::move(cuts))) {
    if (!loop) average(run, false);
    even.push_back(resample(run, spacing_mm));
    // Straight runs need no points in between: they only crowd the tessellation's constraints.
    few.push_back(simplifyPolyline(even.back(), 0.02 * spacing_mm));
  }
  const Points out = joinRuns(even, closed), kept = joinRuns(few, closed);
  return kept.size() >= (closed ? 3u : 2u) ? kept : out;
}

Points fairTrace(const Points& trace, const Points& smooth, bool closed, double spacing_mm, double max_tolerance_mm) {
  if (trace.empty() || smooth.size() < 3 || !(spacing_mm > 0)) return smooth;
  double squares = 0;
  for (const Eigen::Vector2d& p : trace) squares += std::pow(distanceToPolyline(smooth, closed, p), 2);
  const double tolerance = std::min(3 * std::sqrt(squares / static_cast<double>(trace.size())), max_tolerance_mm);
  Points ring = smooth;
  if (closed) ring.push_back(ring.front());
  Points q = simplifyPolyline(ring, tolerance);
  if (q.size() < (closed ? 4u : 2u)) return smooth;
  // Corners: control points where the simplified line turns sharply; runs end there.
  std::vector<size_t> corners;
  const size_t n = q.size() - 1;  // closed: q[n] == q[0]
  for (size_t i = closed ? 0 : 1; i < n; ++i)
    if (turnAt(q[i == 0 ? n - 1 : i - 1], q[i], q[i + 1]) > kCornerTurn) corners.push_back(i);
  // The curve is known only to within the noise: points that resolve less than a quarter of it
  // resolve the hand's wobble, and every one of them becomes a crease vertex of the hull and a
  // constraint of the tessellation (a traced clutch kept 324 points where 38 were drawn, and its
  // mesh had triangles of 0.07 degrees).
  const double keep = std::max(0.02 * spacing_mm, tolerance / 4);
  if (closed && corners.empty()) {
    Points out = simplifyPolyline(hermiteRun(q, true, spacing_mm), keep);
    out.pop_back();  // the first point again
    return out.size() >= 3 ? out : smooth;
  }
  if (closed) q.pop_back();  // the first point again
  std::vector<Points> curves;
  for (const Points& run : runsBetweenCorners(std::move(q), closed, std::move(corners)))
    curves.push_back(simplifyPolyline(hermiteRun(run, false, spacing_mm), keep));
  return joinRuns(curves, closed);
}

double turnAt(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const Eigen::Vector2d in = b - a, out = c - b;
  return std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out));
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
