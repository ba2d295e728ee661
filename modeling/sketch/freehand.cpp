#include "sketch/freehand.h"

#include <cmath>

namespace sf {
namespace {

// Douglas-Peucker: the fewest points that stay within `tolerance` of the polyline.
void simplify(const std::vector<Eigen::Vector2d>& p, size_t a, size_t b, double tolerance, std::vector<char>& keep) {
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

std::vector<Eigen::Vector2d> smoothFreehand(const std::vector<Eigen::Vector2d>& trace, bool closed, double spacing_mm) {
  std::vector<Eigen::Vector2d> p;
  for (const Eigen::Vector2d& q : trace)
    if (q.allFinite() && (p.empty() || (q - p.back()).norm() > 1e-9)) p.push_back(q);
  if (p.size() < 3 || !(spacing_mm > 0)) return p;
  const size_t n = p.size();
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<Eigen::Vector2d> s = p;
    for (size_t i = 0; i < n; ++i) {
      if (!closed && (i == 0 || i + 1 == n)) continue;
      s[i] = 0.25 * p[(i + n - 1) % n] + 0.5 * p[i] + 0.25 * p[(i + 1) % n];
    }
    p = std::move(s);
  }
  if (closed) p.push_back(p.front());
  std::vector<Eigen::Vector2d> out{p.front()};
  double carried = 0;  // length since the last emitted point
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const double length = (p[i + 1] - p[i]).norm();
    double at = spacing_mm - carried;
    while (at <= length) {
      out.push_back(p[i] + (p[i + 1] - p[i]) * (at / length));
      at += spacing_mm;
    }
    carried = length - (at - spacing_mm);
  }
  if (closed) {
    if ((out.back() - out.front()).norm() < 0.5 * spacing_mm) out.pop_back();
  } else if ((out.back() - p.back()).norm() > 1e-9) {
    if ((out.back() - p.back()).norm() < 0.5 * spacing_mm && out.size() > 1) out.back() = p.back();
    else out.push_back(p.back());
  }
  // Straight runs need no points in between: they only crowd the tessellation's constraints.
  std::vector<char> keep(out.size(), 0);
  keep.front() = keep.back() = 1;
  simplify(out, 0, out.size() - 1, 0.02 * spacing_mm, keep);
  std::vector<Eigen::Vector2d> kept;
  for (size_t i = 0; i < out.size(); ++i)
    if (keep[i]) kept.push_back(out[i]);
  return kept.size() >= (closed ? 3u : 2u) ? kept : out;
}

}  // namespace sf
