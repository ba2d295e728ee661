#include "sketch/symmetry.h"

#include <clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {
namespace {

constexpr double kUnitsPerMm = 1e4;  // Clipper's integer grid: a tenth of a micrometre
constexpr double kSelfSymmetric_mm = 1e-3;

ClipperLib::Path toPath(const std::vector<Eigen::Vector2d>& points, double u_sign = 1) {
  ClipperLib::Path path;
  for (const Eigen::Vector2d& p : points)
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(u_sign * p.x() * kUnitsPerMm)),
                      static_cast<ClipperLib::cInt>(std::llround(p.y() * kUnitsPerMm)));
  return path;
}

double distanceToPolyline(const std::vector<Eigen::Vector2d>& line, bool closed, const Eigen::Vector2d& q) {
  double d = 1e300;
  const size_t n = line.size(), segments = closed ? n : n - 1;
  for (size_t i = 0; i < segments; ++i) {
    const Eigen::Vector2d a = line[i], b = line[(i + 1) % n];
    const double len2 = (b - a).squaredNorm();
    const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    d = std::min(d, (a + t * (b - a) - q).norm());
  }
  return d;
}

Eigen::Vector2d mirrored(const Eigen::Vector2d& p) { return {-p.x(), p.y()}; }

// The symmetric outline: the x >= 0 half of `outline` united with its mirror image; empty when
// nothing of it lies at x >= 0.
std::vector<Eigen::Vector2d> symmetricOutline(const std::vector<Eigen::Vector2d>& outline) {
  double reach = 0;
  for (const auto& p : outline) reach = std::max({reach, std::abs(p.x()), std::abs(p.y())});
  const auto big = static_cast<ClipperLib::cInt>(std::llround((2 * reach + 1) * kUnitsPerMm));
  ClipperLib::Clipper half;
  half.AddPath(toPath(outline), ClipperLib::ptSubject, true);
  half.AddPath({{0, -big}, {big, -big}, {big, big}, {0, big}}, ClipperLib::ptClip, true);
  ClipperLib::Paths right;
  half.Execute(ClipperLib::ctIntersection, right, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  ClipperLib::Clipper both;
  for (ClipperLib::Path p : right) {
    both.AddPath(p, ClipperLib::ptSubject, true);
    for (auto& q : p) q.X = -q.X;
    both.AddPath(p, ClipperLib::ptSubject, true);
  }
  ClipperLib::Paths united;
  both.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  const ClipperLib::Path* outer = nullptr;
  double largest = 0;
  for (const auto& p : united)
    if (const double a = std::abs(ClipperLib::Area(p)); a > largest) largest = a, outer = &p;
  std::vector<Eigen::Vector2d> out;
  if (outer)
    for (const auto& q : *outer) out.emplace_back(static_cast<double>(q.X) / kUnitsPerMm, static_cast<double>(q.Y) / kUnitsPerMm);
  return out;
}

bool ownMirror(const Stroke& s) {
  return std::all_of(s.points.begin(), s.points.end(),
                     [&](const Eigen::Vector2d& p) { return distanceToPolyline(s.points, s.closed, mirrored(p)) <= kSelfSymmetric_mm; });
}

}  // namespace

Sketch mirrorForSymmetry(Sketch sketch, Diagnostics& diag) {
  if (sketch.symmetry != Symmetry::X) return sketch;
  const Sketch drawn = sketch;
  for (View v : {View::Front, View::Top}) {
    std::vector<Stroke>& strokes = sketch.view(v).strokes;
    const size_t count = strokes.size();
    for (size_t i = 0; i < count; ++i) {
      Stroke& s = strokes[i];
      if (s.type == StrokeType::Silhouette) {
        if (!s.closed || s.points.size() < 3) continue;  // validation refuses it
        std::vector<Eigen::Vector2d> symmetric = symmetricOutline(s.points);
        if (symmetric.size() < 3) continue;
        double off = 0;
        for (const auto& p : s.points) off = std::max(off, distanceToPolyline(symmetric, true, p));
        if (off > kSymmetryTolerance_mm) {
          char text[64];
          std::snprintf(text, sizeof text, "%.1f mm", off);
          diag.warning(Code::NotSymmetric,
                       "The " + std::string(viewName(v)) + " outline '" + s.id + "' is not symmetric about x = 0: a point lies " + text +
                           " from the mirror image of its other half. The design is symmetric (\"symmetry\": \"x\"), so its x >= 0 half is used on both sides.",
                       s.id);
        }
        s.points = std::move(symmetric);
        continue;
      }
      if (ownMirror(s)) continue;
      Stroke copy = s;
      copy.id = s.id + kMirrorSuffix;
      for (auto& p : copy.points) p = mirrored(p);
      if (!s.pair.empty()) copy.pair = s.pair + kMirrorSuffix;
      strokes.push_back(std::move(copy));
    }
  }
  // The side view: copies of the partners of mirrored front/top features, and the far sides of
  // its own unpaired seams and folds.
  std::vector<Stroke>& side = sketch.view(View::Side).strokes;
  const size_t count = side.size();
  for (size_t i = 0; i < count; ++i) {
    const Stroke& s = side[i];
    if (s.type == StrokeType::Silhouette) continue;
    Stroke copy = s;
    copy.id = s.id + kMirrorSuffix;
    if (!s.pair.empty()) {
      if (!findStroke(sketch, s.pair + kMirrorSuffix)) continue;  // its partner is its own mirror image
      copy.pair = s.pair + kMirrorSuffix;
    } else if (s.type == StrokeType::Border) {
      continue;
    } else {
      copy.far_side = true;
    }
    side.push_back(std::move(copy));
  }
  return sketch;
}

}  // namespace sf
