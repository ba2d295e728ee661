#include "sketch/validate_sketch.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sf {
namespace {

std::string strokePath(View v, int index) {
  return std::string("/views/") + viewName(v) + "/strokes/" + std::to_string(index);
}

std::string mm(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x << " mm";
  return s.str();
}

const char* axisName(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

// Silhouettes: closed, at least three distinct points, non-zero area, no self-intersection.
bool checkSilhouettes(const Sketch& sketch, Diagnostics& diag) {
  bool ok = true;
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[i];
      if (s.type != StrokeType::Silhouette) continue;
      if (!s.closed) {
        const double gap = (s.points.front() - s.points.back()).norm();
        diag.error(Code::SilhouetteNotClosed,
                   "Silhouette '" + s.id + "' in the " + viewName(v) + " view is not closed (its ends are " + mm(gap) +
                       " apart); a silhouette must be a closed outline (\"closed\": true).",
                   s.id, strokePath(v, i));
        ok = false;
        continue;
      }
      const Outline o = Outline::fromStroke(s);
      if (o.size() < 3 || allCollinear(o.points)) {
        diag.error(Code::SilhouetteZeroArea,
                   "Silhouette '" + s.id + "' in the " + viewName(v) + " view encloses no area (" +
                       std::to_string(o.size()) + " distinct points); draw the outline around the object.",
                   s.id, strokePath(v, i));
        ok = false;
        continue;
      }
      if (const auto at = whereNotSimple(o.points)) {
        char where[64];
        std::snprintf(where, sizeof where, " near (%.1f, %.1f) mm", at->x(), at->y());
        diag.error(Code::SilhouetteSelfIntersecting,
                   "Silhouette '" + s.id + "' in the " + viewName(v) + " view crosses itself" + where +
                       "; an outline must not intersect itself.",
                   s.id, strokePath(v, i));
        ok = false;
      }
    }
  }
  return ok;
}

bool hasSilhouette(const Sketch& sketch, View v) {
  for (const Stroke& s : sketch.view(v).strokes)
    if (s.type == StrokeType::Silhouette) return true;
  return false;
}

void checkSharedAxes(const Sketch& sketch, Diagnostics& diag) {
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const View va = kAllViews[a], vb = kAllViews[b];
      const int axis = sharedAxis(va, vb);
      double alo, ahi, blo, bhi;
      if (!silhouetteExtent(sketch, va, axis, alo, ahi) || !silhouetteExtent(sketch, vb, axis, blo, bhi)) continue;
      const double diff = std::max(std::abs(alo - blo), std::abs(ahi - bhi));
      const double tol = sharedAxisTolerance(alo, ahi, blo, bhi);
      const std::string what = std::string("The ") + viewName(va) + " silhouettes span " + axisName(axis) + " from " +
                               mm(alo) + " to " + mm(ahi) + ", the " + viewName(vb) + " silhouettes from " + mm(blo) +
                               " to " + mm(bhi);
      if (diff > tol)
        diag.error(Code::ViewsDisagree, what + "; the views must agree on their shared axis (tolerance " + mm(tol) + ").");
      else if (diff > 1e-9)
        diag.warning(Code::ViewsDisagree, what + "; the model follows the narrower extent, so the outlines are not matched exactly there.");
    }
}

void checkPairs(const Sketch& sketch, Diagnostics& diag) {
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[i];
      if (s.pair.empty()) continue;
      const std::string path = strokePath(v, i) + "/pair";
      if (s.type == StrokeType::Silhouette) {
        diag.error(Code::PairOnSilhouette,
                   "Silhouette '" + s.id + "' names a pair ('" + s.pair + "'); only borders, seams and folds can be paired.",
                   s.id, path);
        continue;
      }
      const auto ref = findStroke(sketch, s.pair);
      if (!ref) {
        diag.error(Code::PairUnknown, "Stroke '" + s.id + "' is paired with '" + s.pair + "', but no stroke has that id.",
                   s.id, path);
        continue;
      }
      const Stroke& partner = strokeAt(sketch, *ref);
      if (ref->view == v) {
        diag.error(Code::PairSameView,
                   "Stroke '" + s.id + "' is paired with '" + s.pair + "' in the same (" + viewName(v) +
                       ") view; a pair is the same feature drawn in a second view.",
                   s.id, path);
      } else if (partner.type != s.type) {
        diag.error(Code::PairTypeMismatch,
                   "Stroke '" + s.id + "' is a " + strokeTypeName(s.type) + " but its pair '" + s.pair + "' is a " +
                       strokeTypeName(partner.type) + "; both must be of the same type.",
                   s.id, path);
      } else if (partner.pair != s.id) {
        diag.error(Code::PairNotSymmetric,
                   "Stroke '" + s.id + "' pairs '" + s.pair + "', but '" + s.pair + "' " +
                       (partner.pair.empty() ? std::string("pairs nothing") : "pairs '" + partner.pair + "'") +
                       "; pairing must be symmetric.",
                   s.id, path);
      }
    }
  }
}

void checkFeaturesMeetSilhouette(const Sketch& sketch, Diagnostics& diag) {
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    const std::vector<Outline> outlines = silhouetteOutlines(sketch, v);
    if (outlines.empty()) continue;  // a view without silhouette is clipped by the model's projection later
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[i];
      if (s.type == StrokeType::Silhouette) continue;
      bool meets = false;
      for (const Outline& o : outlines) meets = meets || polylineMeetsRegion(s.points, s.closed, o.points);
      if (!meets)
        diag.error(Code::FeatureOutsideSilhouette,
                   std::string("The ") + strokeTypeName(s.type) + " '" + s.id + "' lies entirely outside the " +
                       viewName(v) + " silhouette; draw it on the object.",
                   s.id, strokePath(v, i));
    }
  }
}

// How far (mm, at most `reach`) the view's surface extends from q in direction n: until the ray
// leaves the silhouettes or comes within a step of a border (the surface is trimmed there).
double roomAlong(const std::vector<Outline>& outlines, const std::vector<const Stroke*>& borders, const Eigen::Vector2d& q,
                 const Eigen::Vector2d& n, double reach) {
  const double step = reach / 40;
  double r = 0;
  while (r < reach) {
    const Eigen::Vector2d p = q + (r + step) * n;
    if (!insideOutlines(outlines, p)) break;
    bool at_border = false;
    for (const Stroke* b : borders) at_border = at_border || distanceToPolyline(b->points, b->closed, p) < step;
    if (at_border) break;
    r += step;
  }
  return r;
}

// A fold bends the surface on its left (seen along its drawing direction) over the region radius
// of the material; a fold with the silhouette or a border closer than half of it along most of
// its length cannot bend as drawn.
void checkFoldsHaveRoom(const Sketch& sketch, Diagnostics& diag) {
  const double reach = sketch.material.foldRegionRadius_mm();
  if (!(reach > 0)) return;
  for (View v : kAllViews) {
    const auto& strokes = sketch.view(v).strokes;
    const std::vector<Outline> outlines = silhouetteOutlines(sketch, v);
    if (outlines.empty()) continue;
    std::vector<const Stroke*> borders;
    for (const Stroke& s : strokes)
      if (s.type == StrokeType::Border) borders.push_back(&s);
    for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
      const Stroke& s = strokes[static_cast<size_t>(i)];
      if (s.type != StrokeType::Fold) continue;
      double length = 0, roomy = 0;
      std::vector<double> rooms;
      for (size_t k = 0; k + 1 < s.points.size(); ++k) {
        const Eigen::Vector2d a = s.points[k], d = s.points[k + 1] - a;
        const double l = d.norm();
        if (l <= 0) continue;
        const Eigen::Vector2d left(-d.y() / l, d.x() / l);
        const int samples = 1 + static_cast<int>(l / (reach / 4));
        for (int j = 0; j < samples; ++j) {
          const Eigen::Vector2d q = a + (j + 0.5) / samples * d;
          if (!insideOutlines(outlines, q)) continue;  // an overshoot beyond the outline is clipped
          const double room = roomAlong(outlines, borders, q, left, reach);
          length += l / samples;
          roomy += room >= reach / 2 ? l / samples : 0;
          rooms.push_back(room);
        }
      }
      if (rooms.empty() || roomy >= length / 2) continue;
      std::nth_element(rooms.begin(), rooms.begin() + static_cast<long>(rooms.size() / 2), rooms.end());
      diag.error(Code::FoldNoRoom,
                 "The fold '" + s.id + "' has no room to bend: it bends the surface up to " + mm(reach) +
                     " to its left (seen along the drawing direction; 15 times the leather's thickness), but the " + viewName(v) +
                     " silhouette or a border is only " + mm(rooms[rooms.size() / 2]) +
                     " away along most of it. Draw it further from the edge, draw it the other way round, or use thinner leather.",
                 s.id, strokePath(v, i));
    }
  }
}

}  // namespace

bool silhouetteExtent(const Sketch& sketch, View view, int world_axis, double& lo, double& hi) {
  const ViewFrame f = ViewFrame::of(view);
  if (world_axis != f.u_axis && world_axis != f.v_axis) return false;
  const int c = world_axis == f.u_axis ? 0 : 1;
  bool any = false;
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const Stroke& s : sketch.view(view).strokes) {
    if (s.type != StrokeType::Silhouette) continue;
    for (const auto& p : s.points) {
      lo = std::min(lo, p[c]);
      hi = std::max(hi, p[c]);
      any = true;
    }
  }
  return any;
}

namespace {

// Points a stroke may have. A freehand stroke sampled every millimetre stays far below it; a
// 100,000-point silhouette overflowed the stack in CGAL's lazy exact arithmetic (its evaluation
// recurses along the chain of constructions the hull builds from the outline).

bool checkPointCounts(const Sketch& sketch, Diagnostics& diag) {
  bool ok = true;
  for (View v : kAllViews)
    for (const Stroke& s : sketch.view(v).strokes)
      if (s.points.size() < 2) {  // its points were one point (withoutRepeatedPoints)
        diag.error(Code::TooFewPoints,
                   "Stroke '" + s.id + "' has no length: its points lie within " + mm(kSamePoint_mm) + " of each other. Draw it longer or delete it.",
                   s.id);
        ok = false;
      } else if (s.points.size() > kMaxStrokePoints) {
        diag.error(Code::TooManyPoints,
                   "Stroke '" + s.id + "' has " + std::to_string(s.points.size()) + " points; a stroke may have at most " +
                       std::to_string(kMaxStrokePoints) + ". Simplify it (a point every millimetre or two is plenty).",
                   s.id);
        ok = false;
      }
  return ok;
}

}  // namespace

bool validateSketch(const Sketch& sketch, Diagnostics& diag) {
  const size_t before = diag.errors.size();
  if (!checkPointCounts(sketch, diag)) return false;  // the checks below would take long on them
  const bool silhouettes_ok = checkSilhouettes(sketch, diag);
  int silhouetted = 0;
  for (View v : kAllViews) silhouetted += hasSilhouette(sketch, v) ? 1 : 0;
  if (silhouetted < 2)
    diag.error(Code::TooFewSilhouetteViews,
               std::string(silhouetted == 0 ? "No view holds" : "Only one view holds") +
                   " a silhouette; draw the outline in at least two views (front and side, for example).");
  checkPairs(sketch, diag);
  if (silhouettes_ok) {
    checkSharedAxes(sketch, diag);
    checkFeaturesMeetSilhouette(sketch, diag);
    checkFoldsHaveRoom(sketch, diag);
  }
  return diag.errors.size() == before;
}

}  // namespace sf
