#include "cutting/allowance.h"

#include <clipper.hpp>

#include <algorithm>
#include <cmath>

namespace sf {
namespace {

// Clipper works on integers: a tenth of a micrometre per unit keeps pieces of metres exact
// enough and far from its 2^62 range.
constexpr double kUnitsPerMm = 1e4;

ClipperLib::Path toPath(const std::vector<Eigen::Vector2d>& polygon) {
  ClipperLib::Path path;
  path.reserve(polygon.size());
  for (const Eigen::Vector2d& p : polygon)
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x() * kUnitsPerMm)), static_cast<ClipperLib::cInt>(std::llround(p.y() * kUnitsPerMm)));
  if (!ClipperLib::Orientation(path)) std::reverse(path.begin(), path.end());
  return path;
}

Eigen::Vector2d outwardNormal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  return {d.y(), -d.x()};  // to the right of a counter-clockwise outline
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Where the lines p + t d and q + s e meet (they are not parallel).
Eigen::Vector2d meet(const Eigen::Vector2d& p, const Eigen::Vector2d& d, const Eigen::Vector2d& q, const Eigen::Vector2d& e) {
  return p + d * (cross(q - p, e) / cross(d, e));
}

// The mitre at corner p between edge (prev -> p), allowance w0, and edge (p -> next), allowance w1:
// empty where the corner is not convex or the edges are (nearly) in line.
std::vector<Eigen::Vector2d> mitre(const Eigen::Vector2d& prev, const Eigen::Vector2d& p, const Eigen::Vector2d& next, double w0,
                                   double w1) {
  const Eigen::Vector2d d0 = (p - prev).normalized(), d1 = (next - p).normalized();
  if (cross(d0, d1) <= 1e-9) return {};  // concave, or straight on: the strips meet by themselves
  const Eigen::Vector2d n0 = outwardNormal(prev, p), n1 = outwardNormal(p, next);
  const Eigen::Vector2d a = p + n0 * w0, b = p + n1 * w1;
  const Eigen::Vector2d m = meet(a, d0, b, d1);
  const double limit = kMitreLimit * std::max(w0, w1);
  if ((m - p).norm() <= limit) return {p, a, m, b};
  // Cut square: across the mitre's direction at `limit` from the corner.
  const Eigen::Vector2d axis = (m - p).normalized(), across(-axis.y(), axis.x());
  const Eigen::Vector2d c = p + axis * limit;
  return {p, a, meet(a, d0, c, across), meet(b, d1, c, across), b};
}

}  // namespace

double twiceSignedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double a = 0;
  for (size_t i = 0; i < polygon.size(); ++i) a += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return a;
}

std::vector<Eigen::Vector2d> cutOutline(const std::vector<Eigen::Vector2d>& sew, const std::vector<double>& allowance_mm) {
  const size_t n = sew.size();
  if (n < 3 || std::all_of(allowance_mm.begin(), allowance_mm.end(), [](double w) { return w <= 0; })) return sew;
  ClipperLib::Paths parts{toPath(sew)};
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = sew[i], &b = sew[(i + 1) % n];
    const double w = allowance_mm[i];
    if (w > 0 && (b - a).norm() > 0) {
      const Eigen::Vector2d offset = outwardNormal(a, b) * w;
      parts.push_back(toPath({a, b, b + offset, a + offset}));
    }
    const Eigen::Vector2d& next = sew[(i + 2) % n];
    const double w_next = allowance_mm[(i + 1) % n];
    if ((w > 0 || w_next > 0) && (b - a).norm() > 0 && (next - b).norm() > 0) {
      const auto corner = mitre(a, b, next, w, w_next);
      if (corner.size() >= 3) parts.push_back(toPath(corner));
    }
  }
  ClipperLib::Clipper clipper;
  clipper.AddPaths(parts, ClipperLib::ptSubject, true);
  ClipperLib::Paths united;
  clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  // The outer boundary: the largest counter-clockwise path (holes run clockwise).
  const ClipperLib::Path* outer = nullptr;
  double largest = 0;
  for (const ClipperLib::Path& path : united) {
    const double area = ClipperLib::Area(path);
    if (area > largest) largest = area, outer = &path;
  }
  if (!outer) return sew;
  std::vector<Eigen::Vector2d> cut;
  cut.reserve(outer->size());
  for (const ClipperLib::IntPoint& q : *outer) cut.emplace_back(static_cast<double>(q.X) / kUnitsPerMm, static_cast<double>(q.Y) / kUnitsPerMm);
  return cut;
}

}  // namespace sf
