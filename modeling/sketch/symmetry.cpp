#include "sketch/symmetry.h"

#include "sketch/outline_seams.h"

#include "sketch/outline.h"

#include <clipper.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sf {
namespace {

constexpr double kUnitsPerMm = 1e4;  // Clipper's integer grid: a tenth of a micrometre
constexpr double kSelfSymmetric_mm = 1e-3;
// Outline points closer to the axis than this share of the target edge are left out (below).
constexpr double kAxisGap = 0.1;

ClipperLib::Path toPath(const std::vector<Eigen::Vector2d>& points, double u_sign = 1) {
  ClipperLib::Path path;
  for (const Eigen::Vector2d& p : points)
    path.emplace_back(static_cast<ClipperLib::cInt>(std::llround(u_sign * p.x() * kUnitsPerMm)),
                      static_cast<ClipperLib::cInt>(std::llround(p.y() * kUnitsPerMm)));
  return path;
}

// The symmetric outline: the x >= 0 half of `outline` united with its mirror image; empty when
// nothing of it lies at x >= 0.
std::vector<Eigen::Vector2d> symmetricOutline(const std::vector<Eigen::Vector2d>& outline, double axis_gap_mm) {
  double reach = 0;
  for (const auto& p : outline) reach = std::max({reach, std::abs(p.x()), std::abs(p.y())});
  const auto big = static_cast<ClipperLib::cInt>(std::llround((2 * reach + 1) * kUnitsPerMm));
  // A point just beside the axis would put a crease of the hull a sliver away from the plane it
  // is split along (hull/symmetry_plane.h), too thin to mesh: the outline crosses the axis
  // between its neighbours instead.
  std::vector<Eigen::Vector2d> apart;
  for (const auto& p : outline)
    if (p.x() <= 0 || p.x() >= axis_gap_mm) apart.push_back(p);
  ClipperLib::Clipper half;
  half.AddPath(toPath(apart.size() >= 3 ? apart : outline), ClipperLib::ptSubject, true);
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

// Every point of `from` within `tolerance_mm` of polyline `to` (closed or open).
bool allWithin(const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to, bool closed, double tolerance_mm) {
  return std::all_of(from.begin(), from.end(), [&](const Eigen::Vector2d& p) { return distanceToPolyline(to, closed, p) <= tolerance_mm; });
}

bool mirrorWithin(const Stroke& s, double tolerance_mm) { return allWithin(mirrored(s.points), s.points, s.closed, tolerance_mm); }
bool ownMirror(const Stroke& s) { return mirrorWithin(s, kSelfSymmetric_mm); }
bool nearOwnMirror(const Stroke& s) { return mirrorWithin(s, kSymmetryTolerance_mm); }

// An open stroke that crosses the axis once, made exactly symmetric: its x >= 0 part (from the
// crossing, points within `axis_gap_mm` of the axis left out) and that part's mirror image, in
// the stroke's drawing direction. Empty when the stroke does not cross the axis exactly once.
std::vector<Eigen::Vector2d> symmetricPolyline(const std::vector<Eigen::Vector2d>& points, double axis_gap_mm) {
  int crossing = -1;
  for (size_t k = 0; k + 1 < points.size(); ++k)
    if ((points[k].x() < 0) != (points[k + 1].x() < 0)) {
      if (crossing >= 0) return {};
      crossing = static_cast<int>(k);
    }
  if (crossing < 0) return {};
  const Eigen::Vector2d a = points[static_cast<size_t>(crossing)], b = points[static_cast<size_t>(crossing) + 1];
  const Eigen::Vector2d at(0, a.y() + (b.y() - a.y()) * (-a.x()) / (b.x() - a.x()));
  const bool right_first = a.x() >= 0;
  std::vector<Eigen::Vector2d> half{at};  // from the axis outward on the x >= 0 side
  if (right_first) {
    for (int k = crossing; k >= 0; --k)
      if (points[static_cast<size_t>(k)].x() >= axis_gap_mm) half.push_back(points[static_cast<size_t>(k)]);
  } else {
    for (size_t k = static_cast<size_t>(crossing) + 1; k < points.size(); ++k)
      if (points[k].x() >= axis_gap_mm) half.push_back(points[k]);
  }
  std::vector<Eigen::Vector2d> out;
  for (size_t k = half.size(); k-- > 1;) out.push_back(mirrored(half[k]));
  out.insert(out.end(), half.begin(), half.end());
  if (right_first) std::reverse(out.begin(), out.end());
  return out;
}

// Another unpaired-alike stroke of the view, of s's type, that lies within kSymmetryTolerance_mm
// of s's mirror image all along (and it of that stroke): the designer drew both sides. Strokes
// that are paired differently (one paired, the other not) are not taken for each other.
Stroke* drawnMirror(std::vector<Stroke>& strokes, size_t i) {
  const Stroke& s = strokes[i];
  const std::vector<Eigen::Vector2d> image = mirrored(s.points);
  auto near = [&](const std::vector<Eigen::Vector2d>& from, const std::vector<Eigen::Vector2d>& to) {
    return allWithin(from, to, s.closed, kSymmetryTolerance_mm);
  };
  for (size_t j = 0; j < strokes.size(); ++j) {
    Stroke& t = strokes[j];
    if (j == i || t.type != s.type || !t.mirror.empty() || t.pair.empty() != s.pair.empty() || t.closed != s.closed) continue;
    if (near(image, t.points) && near(t.points, image)) return &t;
  }
  return nullptr;
}

}  // namespace

Sketch symmetrizeOutlines(Sketch sketch, Diagnostics& diag) {
  if (sketch.symmetry != Symmetry::X) return sketch;
  const double axis_gap = kAxisGap * sketch.settings.target_edge_mm;
  for (View v : {View::Front, View::Top})
    for (Stroke& s : sketch.view(v).strokes) {
      if (s.type != StrokeType::Silhouette || !s.closed || s.points.size() < 3) continue;  // validation refuses an open one
      std::vector<Eigen::Vector2d> symmetric = symmetricOutline(s.points, axis_gap);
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
    }
  return sketch;
}

Sketch mirrorForSymmetry(Sketch sketch) {
  if (sketch.symmetry != Symmetry::X) return sketch;
  const double axis_gap = kAxisGap * sketch.settings.target_edge_mm;
  for (View v : {View::Front, View::Top}) {
    std::vector<Stroke>& strokes = sketch.view(v).strokes;
    const size_t count = strokes.size();
    for (size_t i = 0; i < count; ++i) {
      Stroke& s = strokes[i];
      if (s.type == StrokeType::Silhouette || !s.mirror.empty() || ownMirror(s)) continue;
      // Drawn to be its own mirror image (a seam round the front of a bag, a border along a
      // symmetric outline): made exactly so, not copied a hair's breadth beside itself.
      if (nearOwnMirror(s)) {
        std::vector<Eigen::Vector2d> symmetric =
            s.closed ? symmetricOutline(s.points, axis_gap) : symmetricPolyline(s.points, axis_gap);
        if (symmetric.size() >= 2) {
          s.points = std::move(symmetric);
          continue;
        }
      }
      // Both sides drawn (a bag's left and right gussets): the other is made s's exact mirror
      // image; a copy beside it would be a second seam a hair's breadth away.
      if (Stroke* other = drawnMirror(strokes, i)) {
        other->points = mirrored(s.points);
        other->mirror = s.id;
        s.mirror = other->id;
        continue;
      }
      Stroke copy = s;
      copy.id = s.id + kMirrorSuffix;
      copy.points = mirrored(s.points);
      if (!s.pair.empty()) copy.pair = s.pair + kMirrorSuffix;
      copy.mirror = s.id;
      s.mirror = copy.id;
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
    if (!s.mirror.empty()) continue;
    Stroke copy = s;
    copy.id = s.id + kMirrorSuffix;
    if (!s.pair.empty()) {
      const std::optional<StrokeRef> partner = findStroke(sketch, s.pair);
      const std::string image = partner ? strokeAt(sketch, *partner).mirror : std::string();
      if (image.empty() || image == s.pair) continue;  // its partner is its own mirror image
      const Stroke& image_stroke = strokeAt(sketch, *findStroke(sketch, image));
      if (image_stroke.pair != copy.id) {  // both sides drawn: the image's partner is this one's mirror
        side[i].mirror = image_stroke.pair;
        continue;
      }
      copy.pair = image;
    } else if (s.type == StrokeType::Border || isOutlineSeam(sketch, View::Side, s)) {
      continue;  // a border trims, and a seam along the outline cuts, through the whole depth
    } else {
      copy.far_side = true;
    }
    copy.mirror = s.id;
    side[i].mirror = copy.id;
    side.push_back(std::move(copy));
  }
  return sketch;
}

StrokeRef mirrorStroke(const Sketch& sketch, StrokeRef ref) {
  if (!ref.valid()) return ref;
  const std::string& image = strokeAt(sketch, ref).mirror;
  return image.empty() ? ref : findStroke(sketch, image).value_or(ref);
}

}  // namespace sf
