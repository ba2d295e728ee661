#include "sketch/conditioning.h"

#include "sketch/symmetry.h"

#include "sketch/freehand.h"
#include "sketch/outline.h"
#include "sketch/stroke_snapping.h"
#include "sketch/validate_sketch.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

namespace sf {
namespace {

std::string mm(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f mm", x);
  return text;
}

// Whether a stroke is sampled as densely as a tablet traces: the median of its segment lengths
// under kTraceSampling_mm, with enough points for smoothing to mean something. (The app's own
// traces, resampled every 2 mm at its usual zoom, are smoothed again, by a few hundredths.)
bool traced(const Stroke& s) {
  if (s.points.size() < 8) return false;
  std::vector<double> lengths;
  for (int i = 0; i < s.segmentCount(); ++i) lengths.push_back((s.segmentEnd(i) - s.segmentStart(i)).norm());
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2] < kTraceSampling_mm;
}

// The farthest an original point lies from the new polyline.
double moved(const std::vector<Eigen::Vector2d>& before, const std::vector<Eigen::Vector2d>& after, bool closed) {
  double worst = 0;
  for (const Eigen::Vector2d& p : before) worst = std::max(worst, distanceToPolyline(after, closed, p));
  return worst;
}

// How far smoothing moved a trace: each sample counts by the middle one of its own distance to
// the smoothed line and its two neighbours', so that a single sample the hand's tremble threw a
// millimetre off the line it was drawing (the tail of a tablet's jitter, a few per thousand
// samples) does not count as the stroke moving; a stretch of the line moving does.
double movedTrace(const std::vector<Eigen::Vector2d>& trace, const std::vector<Eigen::Vector2d>& smooth, bool closed) {
  const size_t n = trace.size();
  std::vector<double> d(n);
  for (size_t i = 0; i < n; ++i) d[i] = distanceToPolyline(smooth, closed, trace[i]);
  double worst = 0;
  for (size_t i = 0; i < n; ++i) {
    // An open trace's ends count by themselves: they are where the stroke was aimed.
    if (!closed && (i == 0 || i + 1 == n)) {
      worst = std::max(worst, d[i]);
      continue;
    }
    std::array<double, 3> three{d[(i + n - 1) % n], d[i], d[(i + 1) % n]};
    std::sort(three.begin(), three.end());
    worst = std::max(worst, three[1]);
  }
  return worst;
}

StrokeConditioning& entry(std::map<std::string, StrokeConditioning>& log, const Stroke& s) {
  StrokeConditioning& e = log[s.id];
  if (e.stroke.empty()) e.stroke = s.id, e.points_before = static_cast<int>(s.points.size());
  return e;
}

// Whether the stroke is a trace conditioning smoothed: a designed outline (a polygon, a sampled
// circle) is where it was meant to be, and is not snapped or levelled.
bool smoothedTrace(const std::map<std::string, StrokeConditioning>& log, const Stroke& s) {
  const auto it = log.find(s.id);
  return it != log.end() && it->second.smoothed;
}

// How near a traced silhouette point must lie to a coordinate to be put on it: half a pixel at
// the app's usual zoom.
constexpr double kHalfPixel_mm = 0.25;

// The shortest a level run of a traced outline along its extent is: the smoothing resolves a
// trace over two kTracedSpacing_mm either side of each point, so an apex it rounds off (one
// turning less than a corner) comes out with a top up to about 4 mm across that is nearly level.
// Twice that: a straight run drawn at the extent is longer.
constexpr double kMinLevelRun_mm = 4 * kTracedSpacing_mm;

// The span of canvas coordinate c over some points: {lowest, highest}.
std::pair<double, double> span(const std::vector<Eigen::Vector2d>& points, int c) {
  double lo = 1e300, hi = -1e300;
  for (const Eigen::Vector2d& p : points) lo = std::min(lo, p[c]), hi = std::max(hi, p[c]);
  return {lo, hi};
}

void smoothTraces(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag) {
  for (View v : kAllViews)
    for (Stroke& s : sketch.view(v).strokes) {
      if (s.points.size() > kMaxStrokePoints || !traced(s)) continue;
      // Faired where that keeps within kMaxMove_mm (closer to the smoothed trace if need be: a
      // point of a noisy trace can lie 0.8 mm off it, and the fairing's own half millimetre comes
      // on top), else only smoothed.
      const std::vector<Eigen::Vector2d> smooth = smoothFreehand(s.points, s.closed, kTracedSpacing_mm);
      if (smooth.size() < 2) continue;
      auto aimed = [&](std::vector<Eigen::Vector2d> p) {  // an open stroke's ends are where it was aimed
        if (!s.closed) p.front() = s.points.front(), p.back() = s.points.back();
        return p;
      };
      std::vector<Eigen::Vector2d> kept;
      double d = kMaxMove_mm + 1;
      for (double tolerance = kMaxFairing_mm; tolerance >= kMaxFairing_mm / 4 && d > kMaxMove_mm; tolerance /= 2)
        d = movedTrace(s.points, kept = aimed(fairTrace(s.points, smooth, s.closed, kTracedSpacing_mm, tolerance)), s.closed);
      if (d > kMaxMove_mm) d = movedTrace(s.points, kept = aimed(smooth), s.closed);
      if (d > kMaxMove_mm) {
        diag.warning(Code::ConditioningSkipped, "Stroke '" + s.id + "' is traced densely, but smoothing it would move it by " + mm(d) +
                                                    " (more than " + mm(kMaxMove_mm) + "); it is modelled as drawn. Redraw it more smoothly.",
                     s.id);
        continue;
      }
      StrokeConditioning& e = entry(log, s);
      s.points = std::move(kept);
      e.smoothed = true;
      e.moved_mm = std::max(e.moved_mm, d);
    }
}

// Length (mm) of the polyline within `tolerance_mm` of the closed polygon, sampled every tenth
// of the tolerance.
double lengthNear(const std::vector<Eigen::Vector2d>& polyline, const std::vector<Eigen::Vector2d>& polygon, double tolerance_mm) {
  double length = 0;
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(10 * (b - a).norm() / tolerance_mm)));
    for (int k = 0; k < steps; ++k)
      if (distanceToPolyline(polygon, true, a + (b - a) * ((k + 0.5) / steps)) <= tolerance_mm) length += (b - a).norm() / steps;
  }
  return length;
}

// Whether the part of a border on a silhouette's region is most of its stretch along the outline:
// what clipping drops within kMaxMove_mm of the outline (a corner's first millimetres) is at most
// a quarter of what it keeps. A border traced just outside the outline, touching it once, is not
// cut down to that touch.
bool mostlyOn(const std::vector<Eigen::Vector2d>& drawn, const std::vector<Eigen::Vector2d>& inner,
              const std::vector<Eigen::Vector2d>& outline) {
  const double kept = PolylineArclength(inner, false).total();
  return lengthNear(drawn, outline, kMaxMove_mm) - lengthNear(inner, outline, kMaxMove_mm) <= 0.25 * kept;
}

// How much of a traced border's end endOnLevelRuns may take off: the foot of a rounded corner
// where a trace's few tenths of tremble leave it.
constexpr double kMaxLevelTrim_mm = 5.0;

// A traced border following an outline that ends past the end of one of the outline's level runs
// at its extent, on a stretch within kMaxMove_mm of that level and kMaxLevelTrim_mm long at most
// (the foot of a rounded corner), ends where the run ends. A bag's bottom opening traced straight
// along a bottom that conditioning levelled a few tenths lower left the outline that far up the
// corners, and the rim across the bag's ends sat above the side view's bottom, which the model
// then did not reach. What it takes off counts in clipped_mm, not as a move.
void endOnLevelRuns(std::vector<Eigen::Vector2d>& along, const std::vector<Eigen::Vector2d>& outline) {
  auto trimBack = [&](int c, double level) {
    double taken = 0;
    for (size_t k = along.size() - 1; k >= 2 && std::abs(along[k][c] - level) <= kMaxMove_mm; --k) {
      taken += (along[k] - along[k - 1]).norm();
      if (taken > kMaxLevelTrim_mm) return;
      if (along[k - 1][c] == level && along[k - 2][c] == level) {
        along.resize(k);
        return;
      }
    }
  };
  for (int c : {0, 1}) {
    const auto [lo, hi] = span(outline, c);
    for (double level : {lo, hi})
      for (int end = 0; end < 2; ++end) {
        if (along.size() >= 3 && along.back()[c] != level) trimBack(c, level);
        std::reverse(along.begin(), along.end());
      }
  }
}

// A border drawn along a silhouette of its view (within kMaxMove_mm all along, or drawn on past
// it at an end) becomes that run of the outline (stroke_snapping's followOutline), as the app's
// border pen makes it: the hull is trimmed along the outline only where the border lies on it.
void bordersOntoOutlines(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag) {
  for (View v : kAllViews) {
    std::vector<const Stroke*> outlines;
    for (const Stroke& s : sketch.view(v).strokes)
      if (s.type == StrokeType::Silhouette && s.closed && s.points.size() >= 3) outlines.push_back(&s);
    for (Stroke& s : sketch.view(v).strokes) {
      if (s.type != StrokeType::Border || s.closed || s.points.size() < 2 || s.points.size() > kMaxStrokePoints) continue;
      for (const Stroke* o : outlines) {
        // Drawn on past the outline: the part on the silhouette follows it, and the rest, which
        // trims nothing, goes; else the rounded corner's first facets, a few tenths under the
        // border, would be opened too, and the rim would leave the border and the other views'
        // outlines there. That is so even where the whole border lies within the band (a bottom
        // drawn 4.5 mm on past where its corners begin: the rim along the sides sat 0.45 mm up),
        // so an end outside is cut first, and the whole border followed only if that fails. A
        // trace that leaves the outline at the foot of a corner ends where the level run ends.
        const std::vector<Eigen::Vector2d>* drawn = &s.points;
        std::optional<std::vector<Eigen::Vector2d>> inner, along;
        if (locate(o->points, s.points.front()) == Side::Outside || locate(o->points, s.points.back()) == Side::Outside) {
          inner = clipToRegion(s.points, o->points);
          if (inner && mostlyOn(s.points, *inner, o->points)) along = followOutline(*inner, o->points, kMaxMove_mm);
          if (along) drawn = &*inner;
          else inner.reset();
        }
        if (!along) along = followOutline(s.points, o->points, kMaxMove_mm);
        if (!along || along->size() < 2) continue;
        // Both ways: an end carried on to the outline's corner (followOutline) leaves every drawn
        // point on the run.
        const double d = std::max(moved(*drawn, *along, false), moved(*along, *drawn, false));
        const size_t followed = along->size();
        if (smoothedTrace(log, s)) endOnLevelRuns(*along, o->points);
        const bool cut = inner || along->size() < followed;
        if (d <= 1e-9 && !cut) break;
        if (d > kMaxMove_mm) {  // the run bulges away from a chord the border cuts
          diag.warning(Code::ConditioningSkipped, "Border '" + s.id + "' runs along silhouette '" + o->id + "', but following it would move it by " +
                                                      mm(d) + " (more than " + mm(kMaxMove_mm) + "); it is modelled as drawn.",
                       s.id);
          break;
        }
        StrokeConditioning& e = entry(log, s);
        if (cut) e.clipped_mm = std::max(0.0, PolylineArclength(s.points, false).total() - PolylineArclength(*along, false).total());
        s.points = std::move(*along);
        e.onto_outline = true;
        e.moved_mm = std::max(e.moved_mm, d);
        break;
      }
    }
  }
}

// Seam and border ends within kMaxMove_mm of a silhouette or another border of their view go
// onto it (stroke_snapping's snapEnds, as the app's pens do; ends drawn past the outline stay):
// a traced seam that stops a few tenths short of the sole leaves the boot's shaft a tube, which
// cannot be flattened.
void snapStrokeEnds(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews) {
    const std::vector<Outline> region = silhouetteOutlines(sketch, v);
    auto& strokes = sketch.view(v).strokes;
    for (Stroke& s : strokes) {
      if ((s.type != StrokeType::Seam && s.type != StrokeType::Border) || s.closed || s.points.size() < 2 ||
          s.points.size() > kMaxStrokePoints)
        continue;
      const double d = snapEnds(s.points, strokes, region, kMaxMove_mm);
      if (d <= 1e-9) continue;
      StrokeConditioning& e = entry(log, s);
      e.ends_snapped = true;
      e.moved_mm = std::max(e.moved_mm, d);
    }
  }
}

// A view's strokes mapped linearly along canvas coordinate c from extent [lo, hi] onto
// [to_lo, to_hi].
struct ExtentMap {
  View view;
  int c;
  double lo, hi, to_lo, to_hi;
  // The extremes land exactly on the new extent (the formula can miss it by an ulp, and the
  // views' extents must then compare equal).
  double operator()(double x) const { return x == hi ? to_hi : x == lo ? to_lo : to_lo + (x - lo) * (to_hi - to_lo) / (hi - lo); }
  // The farthest it moves a point, and the stroke that point is on.
  double worst(const Sketch& sketch, std::string& stroke) const {
    double d = 0;
    for (const Stroke& s : sketch.view(view).strokes)
      for (const Eigen::Vector2d& p : s.points)
        if (std::abs((*this)(p[c]) - p[c]) > d) d = std::abs((*this)(p[c]) - p[c]), stroke = s.id;
    return d;
  }
  void apply(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) const {
    for (Stroke& s : sketch.view(view).strokes) {
      if (s.points.size() > kMaxStrokePoints) continue;
      double d = 0;
      for (Eigen::Vector2d& p : s.points) {
        const double x = (*this)(p[c]);
        d = std::max(d, std::abs(x - p[c]));
        p[c] = x;
      }
      if (d <= 1e-9) continue;
      StrokeConditioning& e = entry(log, s);
      e.extent_snapped = true;
      e.moved_mm = std::max(e.moved_mm, d);
    }
  }
};

// Both views of each pair mapped along their shared axis onto the extent halfway between: which
// of the two is off is not known, and a trace's whole view can be off in scale (a tablet's
// mapping, a scan's), so that mapping one onto the other left a traced bag a quarter percent
// taller or shorter than drawn, and its seams that much longer or shorter. Where that would move
// a stroke more than kMaxMove_mm, the views are left as drawn.
void snapExtents(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag) {
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const View va = kAllViews[static_cast<size_t>(a)], vb = kAllViews[static_cast<size_t>(b)];
      const int axis = sharedAxis(va, vb);
      double alo, ahi, blo, bhi;
      if (!silhouetteExtent(sketch, va, axis, alo, ahi) || !silhouetteExtent(sketch, vb, axis, blo, bhi)) continue;
      const double diff = std::max(std::abs(alo - blo), std::abs(ahi - bhi));
      const double tol = sharedAxisTolerance(alo, ahi, blo, bhi);
      if (diff <= 1e-9 || diff > tol || bhi <= blo || ahi <= alo) continue;
      const int ca = ViewFrame::of(va).canvasCoordinate(axis), cb = ViewFrame::of(vb).canvasCoordinate(axis);
      const double mid_lo = (alo + blo) / 2, mid_hi = (ahi + bhi) / 2;
      const ExtentMap a_halfway{va, ca, alo, ahi, mid_lo, mid_hi}, b_halfway{vb, cb, blo, bhi, mid_lo, mid_hi};
      std::string stroke_a, stroke_b;
      const double worst_a = a_halfway.worst(sketch, stroke_a), worst_b = b_halfway.worst(sketch, stroke_b);
      if (std::max(worst_a, worst_b) <= kMaxMove_mm) {
        a_halfway.apply(sketch, log);
        b_halfway.apply(sketch, log);
        continue;
      }
      const std::string& stroke = worst_a > worst_b ? stroke_a : stroke_b;
      diag.warning(Code::ConditioningSkipped,
                   std::string("The ") + viewName(va) + " and " + viewName(vb) + " views' strokes nearly agree on their extent, but meeting halfway would move '" +
                       stroke + "' by " + mm(std::max(worst_a, worst_b)) + "; they are modelled as drawn. Redraw '" + stroke +
                       "' to the other view's extent.",
                   stroke);
    }
}

// The inner points of an outline's runs at `level` (canvas coordinate c): the hull's exact
// Booleans slow down five-fold on a traced run of a hundred collinear points.
void dropInnerLevelPoints(Stroke& outline, int c, double level) {
  std::vector<Eigen::Vector2d> kept;
  const size_t n = outline.points.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d &prev = outline.points[(i + n - 1) % n], &p = outline.points[i], &next = outline.points[(i + 1) % n];
    if (!(prev[c] == level && p[c] == level && next[c] == level)) kept.push_back(p);
  }
  if (kept.size() >= 3) outline.points = std::move(kept);
}

// The points of an outline within kMaxMove_mm of `level` (canvas coordinate c) and of the
// border `drawn` along it go to that height, and the run's inner points, then on one line, are
// dropped. Returns how far a point moved (0: the outline is unchanged).
double levelRunUnder(Stroke& outline, const std::vector<Eigen::Vector2d>& drawn, int c, double level) {
  double d = 0;
  for (Eigen::Vector2d& p : outline.points)
    if (std::abs(p[c] - level) <= kMaxMove_mm && distanceToPolyline(drawn, false, p) <= kMaxMove_mm)
      d = std::max(d, std::abs(p[c] - level)), p[c] = level;
  if (d <= 1e-9) return 0;
  dropInnerLevelPoints(outline, c, level);
  return d;
}

// Points within `tolerance_mm` of `level` (canvas coordinate c) go onto it. Returns the
// farthest one moved (0: none).
double ontoLevel(std::vector<Eigen::Vector2d>& points, int c, double level, double tolerance_mm) {
  double d = 0;
  for (Eigen::Vector2d& p : points)
    if (p[c] != level && std::abs(p[c] - level) <= tolerance_mm) d = std::max(d, std::abs(p[c] - level)), p[c] = level;
  return d;
}

// A pair of strokes both drawn level along the axis their views share (a bag's opening, a
// boot's top line or a cap's band seen from the front and the side), all of whose points lie
// within kMaxMove_mm of one height, go to that height (the middle of their range). Such a pair
// says where the curve runs around the model, not which point of one stroke is which of the
// other's: drawn a few tenths apart or with a tremble, the two extrusions cut the hull at
// different heights and the model cannot lie on both. A border pair along the outlines (a
// bag's rim) levels the run of each outline it lies along too.
void levelPairs(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  auto logLevelled = [&](const Stroke& s, double d) {
    StrokeConditioning& e = entry(log, s);
    e.levelled = true;
    e.moved_mm = std::max(e.moved_mm, d);
  };
  for (View va : kAllViews)
    for (Stroke& a : sketch.view(va).strokes) {
      if (a.type == StrokeType::Silhouette || a.pair.empty() || a.points.size() > kMaxStrokePoints) continue;
      const std::optional<StrokeRef> partner = findStroke(sketch, a.pair);
      if (!partner || static_cast<int>(partner->view) <= static_cast<int>(va)) continue;  // each pair once, from its earlier view
      Stroke& b = sketch.view(partner->view).strokes[static_cast<size_t>(partner->stroke)];
      if (b.pair != a.id || b.type != a.type || b.points.size() > kMaxStrokePoints) continue;
      const int axis = sharedAxis(va, partner->view);
      const int ca = ViewFrame::of(va).canvasCoordinate(axis), cb = ViewFrame::of(partner->view).canvasCoordinate(axis);
      const auto [alo, ahi] = span(a.points, ca);
      const auto [blo, bhi] = span(b.points, cb);
      const double lo = std::min(alo, blo), hi = std::max(ahi, bhi);
      if (hi - lo <= 1e-9 || hi - lo > 2 * kMaxMove_mm) continue;
      const double level = 0.5 * (lo + hi);
      for (auto [s, v, c] : {std::tuple<Stroke*, View, int>{&a, va, ca}, {&b, partner->view, cb}}) {
        // A border along its view's outline (a rim, a sole line) takes that run of the outline
        // with it, or following the outline afterwards would undo the levelling.
        for (Stroke& o : sketch.view(v).strokes) {
          if (o.type != StrokeType::Silhouette || s->type != StrokeType::Border || o.points.size() > kMaxStrokePoints) continue;
          if (const double d = levelRunUnder(o, s->points, c, level); d > 0) logLevelled(o, d);
        }
        double d = 0;
        for (Eigen::Vector2d& p : s->points) d = std::max(d, std::abs(p[c] - level)), p[c] = level;
        if (d > 1e-9) logLevelled(*s, d);
        // A traced outline's points within kHalfPixel_mm of the level go onto it, as onto another
        // view's outline vertex (snapVertexCoordinates): a traced bucket bag's side outline had a
        // point 0.005 mm under its bottom seam, and the mesher could not separate the two.
        for (Stroke& o : sketch.view(v).strokes) {
          if (o.type != StrokeType::Silhouette || !smoothedTrace(log, o)) continue;
          const double moved_o = ontoLevel(o.points, c, level, kHalfPixel_mm);
          if (moved_o == 0) continue;
          StrokeConditioning& e = entry(log, o);
          e.vertices_snapped = true;
          e.moved_mm = std::max(e.moved_mm, moved_o);
        }
      }
    }
}

// Points `snapped` onto an extent of their outline (canvas coordinate c) go back where they
// were (`before`) where they would make a level run there shorter than kMinLevelRun_mm: the
// rounded tip of an apex, which must stay a tip. Made a plateau, the hull's ridge, and a border
// along it, can run anywhere on it, and the rest of the plateau's outline is not met. On a
// designed outline (`designed`) only a point within kHalfPixel_mm of a run drawn at the level
// stays on it, a bevel too small to see: a sampled ellipse's points next to its apex, 0.17 mm
// under it, and a rounded corner's last facet are the curve as drawn.
void unsnapTips(std::vector<Eigen::Vector2d>& snapped, const std::vector<Eigen::Vector2d>& before, int c, bool designed) {
  const size_t n = snapped.size();
  const auto [lo, hi] = span(snapped, c);
  for (double level : {lo, hi}) {
    size_t start = 0;  // a point not at the level, so no run wraps past it
    while (start < n && snapped[start][c] == level) ++start;
    if (start == n) return;
    for (size_t k = 1; k <= n; ++k) {
      const size_t first = (start + k) % n;
      if (snapped[first][c] != level || snapped[(first + n - 1) % n][c] == level) continue;
      size_t last = first;
      double length = 0;
      while (snapped[(last + 1) % n][c] == level) length += (snapped[(last + 1) % n] - snapped[last]).norm(), last = (last + 1) % n;
      if (designed) {
        // A point stays where it lies beside a drawn run's end: a neighbour at the level, with
        // a neighbour of its own there too, within kHalfPixel_mm.
        auto onRun = [&](size_t j) { return before[j][c] == level && (before[(j + 1) % n][c] == level || before[(j + n - 1) % n][c] == level); };
        for (size_t i = first;; i = (i + 1) % n) {
          const size_t prev = (i + n - 1) % n, next = (i + 1) % n;
          const bool beside = (onRun(prev) && (before[i] - before[prev]).norm() <= kHalfPixel_mm) ||
                              (onRun(next) && (before[i] - before[next]).norm() <= kHalfPixel_mm);
          if (before[i][c] != level && !beside) snapped[i] = before[i];
          if (i == last) break;
        }
        continue;
      }
      if (last == first || length >= kMinLevelRun_mm) continue;
      for (size_t i = first;; i = (i + 1) % n) {
        if (before[i][c] != level) snapped[i] = before[i];
        if (i == last) break;
      }
    }
  }
}

// Silhouette points of a later view within kHalfPixel_mm of an earlier view's silhouette
// vertex coordinate on the axis they share go exactly there (stroke_snapping's
// snapToCoordinates, as the app does): outline corners at almost the same height in two views
// leave hull faces a hundredth of a millimetre wide, which the mesher cannot mesh. A designed
// outline (not a trace) keeps its heights but for the views' common extent: a tote's side
// drawn with corners bevelled 0.11 mm left the hull a strip that thin all along its bottom,
// and the mesher failed on it; the heights of a boot's outline vertices, a few tenths from the
// front's, are drawn so.
void snapVertexCoordinates(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const View va = kAllViews[static_cast<size_t>(a)], vb = kAllViews[static_cast<size_t>(b)];
      const int axis = sharedAxis(va, vb);
      const ViewFrame fa = ViewFrame::of(va), fb = ViewFrame::of(vb);
      const int ca = fa.canvasCoordinate(axis), cb = fb.canvasCoordinate(axis);
      std::vector<double> coordinates;
      for (const Stroke& s : sketch.view(va).strokes)
        if (s.type == StrokeType::Silhouette)
          for (const Eigen::Vector2d& p : s.points) coordinates.push_back(p[ca]);
      if (coordinates.empty()) continue;
      const auto [lo, hi] = std::minmax_element(coordinates.begin(), coordinates.end());
      const std::vector<double> extent{*lo, *hi};
      for (Stroke& s : sketch.view(vb).strokes) {
        if (s.type != StrokeType::Silhouette) continue;
        const std::vector<Eigen::Vector2d> before = s.points;
        const bool designed = !smoothedTrace(log, s);
        snapToCoordinates(s.points, cb, designed ? extent : coordinates, kHalfPixel_mm);
        unsnapTips(s.points, before, cb, designed);
        if (s.points == before) continue;
        StrokeConditioning& e = entry(log, s);
        e.vertices_snapped = true;
        e.moved_mm = std::max(e.moved_mm, moved(before, s.points, s.closed));
      }
    }
}

// How steep a traced outline's segment may run and still belong to a level run: 3 degrees, far
// steeper than the tenths a tablet's tremble leaves over a faired straight edge, and flatter than
// the first facet of a corner rounded tighter than about 20 mm (a larger one's foot within
// kMaxMove_mm of the level is levelled with it).
constexpr double kLevelSlope = 0.05;

// How far past a level run's end a straight edge drawn level turns down into its side (a bag's
// rounded corner, up to a radius of about 55 mm) and a dome's crown does not (one of 80 mm
// radius or more turns less than 15 degrees there): the run is a crown's top, which must stay
// rounded. Levelled, a cap's crown became a plateau 20 mm across, and a gore seam drawn down
// from the top of the front view started 13 mm down the plateau's side.
constexpr double kCornerReach_mm = 20.0;
constexpr double kCornerSteepness = 0.364;  // tan 20 degrees

// The stretch of a closed outline through `seed` between two corners (turns over kCornerTurn,
// the smoothing's), every point of it within kMaxMove_mm of `level` (canvas coordinate c): a
// flat top drawn with corners, tilted by the trace's tremble however short it is (a traced
// clutch's side, 8 mm across and 0.6 mm higher at one corner: the front's zip along its top
// was trimmed nowhere). Empty when there is none.
std::vector<size_t> stretchBetweenCorners(const std::vector<Eigen::Vector2d>& points, int c, double level, size_t seed) {
  const size_t n = points.size();
  auto corner = [&](size_t i) { return cornerAt(points, i); };
  // The points after the seed (step n - 1: before it) up to the first corner, or empty when
  // the outline leaves the band first.
  auto toCorner = [&](size_t step) {
    std::vector<size_t> out;
    for (size_t i = (seed + step) % n; i != seed; i = (i + step) % n) {
      if (std::abs(points[i][c] - level) > kMaxMove_mm) return std::vector<size_t>{};
      out.push_back(i);
      if (corner(i)) return out;
    }
    return std::vector<size_t>{};
  };
  const std::vector<size_t> before = toCorner(n - 1), after = toCorner(1);
  // A seed between corners needs both; a seed at a corner is one end, and the stretch runs on
  // to the next corner either way it can.
  if (!corner(seed) && (before.empty() || after.empty())) return {};
  std::vector<size_t> stretch{seed};
  stretch.insert(stretch.end(), before.begin(), before.end());
  stretch.insert(stretch.end(), after.begin(), after.end());
  return stretch.size() >= 2 ? stretch : std::vector<size_t>{};
}

// Marks in `on` the run of a closed outline that lies level at `level` (canvas coordinate c)
// through point `seed`: the seed, and the points on either side reached by segments no steeper
// than kLevelSlope, within kMaxMove_mm of the level. Nothing is marked for a run shorter than
// kMinLevelRun_mm (the rounded tip of an apex), nor for one whose outline turns down steeper
// than kCornerSteepness within kCornerReach_mm (or the run's length) past neither end (a crown).
// A stretch between corners is marked whatever its length and slope.
void markLevelRun(const std::vector<Eigen::Vector2d>& points, int c, double level, size_t seed, std::vector<bool>& on) {
  const size_t n = points.size();
  if (const std::vector<size_t> stretch = stretchBetweenCorners(points, c, level, seed); !stretch.empty()) {
    for (size_t i : stretch) on[i] = true;
    return;
  }
  auto flat = [&](size_t from, size_t to) {
    const Eigen::Vector2d d = points[to] - points[from];
    return std::abs(d[c]) <= kLevelSlope * std::abs(d[1 - c]) && std::abs(points[to][c] - level) <= kMaxMove_mm;
  };
  std::vector<size_t> run{seed};
  double length = 0;
  size_t count = 1;  // points in the run: a whole level outline stops when every point is in
  auto walk = [&](size_t step) {  // n - 1: backwards, 1: forwards; returns the run's last point
    size_t i = seed;
    for (; count < n; ++count) {
      const size_t next = (i + step) % n;
      if (!flat(i, next)) break;
      length += (points[next] - points[i]).norm();
      run.push_back(i = next);
    }
    return i;
  };
  const size_t first = walk(n - 1), last = walk(1);
  if (length < kMinLevelRun_mm) return;
  auto turnsDown = [&](size_t end, size_t step) {
    const double reach = std::max(kCornerReach_mm, length);
    double along = 0;
    for (size_t i = end, k = 0; k < n && along < reach; ++k) {
      const size_t next = (i + step) % n;
      const Eigen::Vector2d d = points[next] - points[i];
      if (std::abs(d[c]) > kCornerSteepness * std::abs(d[1 - c])) return true;
      along += d.norm();
      i = next;
    }
    return false;
  };
  if (count < n && !turnsDown(first, n - 1) && !turnsDown(last, 1)) return;
  for (size_t i : run) on[i] = true;
}

// Marks in `on` the points between two marked ones (the shorter way round a closed outline is
// not asked: every point between must lie within kMaxMove_mm of `level`): a wobble of the
// trace that splits one level run in two (a traced backpack's bottom rose 0.5 mm over 30 mm,
// steeper than a level run's segments, and the bottom opening along it came out as two holes).
void fillLevelGaps(const std::vector<Eigen::Vector2d>& points, int c, double level, std::vector<bool>& on) {
  const size_t n = points.size();
  for (size_t start = 0; start < n; ++start) {
    if (!on[start] || on[(start + 1) % n]) continue;  // the last point of a marked run
    size_t end = (start + 1) % n;
    while (!on[end] && std::abs(points[end][c] - level) <= kMaxMove_mm) end = (end + 1) % n;
    if (!on[end]) continue;  // the outline leaves the band before the next run
    for (size_t i = (start + 1) % n; i != end; i = (i + 1) % n) on[i] = true;
  }
}

// A traced silhouette's run along its extent on an axis its view shares with another silhouetted
// view goes onto that extent (a clutch's bottom, a tote's top, a box's side): the nearly level
// run (markLevelRun) through each point within kMaxMove_mm of the extent. Traced, such a run wobbles a
// few tenths about the extent, and its corners keep their own tremble. Where the other view
// reaches the extent at a point (a clutch's bottom seen from the side comes to a V), the hull's
// bottom was this run's face along a strip a hundredth of a millimetre wide, whose slivers make
// the deformation systems singular; where the other view is level there too (a tote's top seen
// from the side), the model could touch that outline only where this one reached its extent.
// After snapExtents, so both views agree.
void levelExtentRuns(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews)
    for (View other : kAllViews) {
      if (other == v || silhouetteOutlines(sketch, other).empty()) continue;
      const int c = ViewFrame::of(v).canvasCoordinate(sharedAxis(v, other));
      for (Stroke& s : sketch.view(v).strokes) {
        if (s.type != StrokeType::Silhouette || !s.closed || !smoothedTrace(log, s)) continue;
        const auto [lo, hi] = span(s.points, c);
        for (double level : {lo, hi}) {
          std::vector<bool> on(s.points.size(), false);
          for (size_t i = 0; i < s.points.size(); ++i)
            if (std::abs(s.points[i][c] - level) <= kMaxMove_mm && !on[i]) markLevelRun(s.points, c, level, i, on);
          if (std::count(on.begin(), on.end(), true) < 2) continue;  // an apex: nothing to level
          fillLevelGaps(s.points, c, level, on);
          double d = 0;
          for (size_t i = 0; i < s.points.size(); ++i)
            if (on[i]) d = std::max(d, std::abs(s.points[i][c] - level)), s.points[i][c] = level;
          dropInnerLevelPoints(s, c, level);
          if (d <= 1e-9) continue;
          StrokeConditioning& e = entry(log, s);
          e.levelled = true;
          e.moved_mm = std::max(e.moved_mm, d);
        }
      }
    }
}

// How near the level a tip's point is already on it: the report's tolerance for a model point
// beyond an outline (constraint_figures' kProtrusionTolerance_mm).
constexpr double kTipSliver_mm = 0.05;

// Whether some silhouette of the view runs level at `level` (two consecutive points there, on
// canvas coordinate c).
bool runsLevelAt(const Sketch& sketch, View view, int c, double level) {
  for (const Stroke& s : sketch.view(view).strokes) {
    if (s.type != StrokeType::Silhouette) continue;
    const size_t n = s.points.size();
    for (size_t i = 0; i + (s.closed ? 0 : 1) < n; ++i)
      if (s.points[i][c] == level && s.points[(i + 1) % n][c] == level) return true;
  }
  return false;
}

// A traced silhouette's points within kTipSliver_mm of its extent on an axis its view shares
// with another, where a silhouette of the other view runs level (after the levelling), go onto
// it: a point kept that close under the other view's level top left the hull a face that thin
// (a traced clutch's side tip, 0.04 mm under the zip over 6 mm), which the mesher could not
// mesh. Under a crown of the other view a tip stays a tip (unsnapTips).
void closeSlivers(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews)
    for (View other : kAllViews) {
      if (other == v) continue;
      const int axis = sharedAxis(v, other);
      const int c = ViewFrame::of(v).canvasCoordinate(axis), oc = ViewFrame::of(other).canvasCoordinate(axis);
      for (Stroke& s : sketch.view(v).strokes) {
        if (s.type != StrokeType::Silhouette || !s.closed || !smoothedTrace(log, s)) continue;
        const auto [lo, hi] = span(s.points, c);
        double d = 0;
        for (double level : {lo, hi}) {
          if (runsLevelAt(sketch, other, oc, level)) d = std::max(d, ontoLevel(s.points, c, level, kTipSliver_mm));
        }
        if (d == 0) continue;
        StrokeConditioning& e = entry(log, s);
        e.levelled = true;
        e.moved_mm = std::max(e.moved_mm, d);
      }
    }
}

// How far across a traced apex may go to meet a seam drawn up to it: a cap's crown, level to a
// tenth over several millimetres, puts its traced apex anywhere there.
constexpr double kApexReach_mm = 5.0;

// The tip of a closed outline at `level` (canvas coordinate c): its one point there, or two
// neighbours there less than 2 kApexReach_mm apart (a rounded tip whose second point was
// snapped to the other view's apex height). {first, count}, count 0 when there is none.
std::pair<size_t, size_t> tipAt(const std::vector<Eigen::Vector2d>& points, int c, double level) {
  const size_t n = points.size();
  std::vector<size_t> at;
  for (size_t i = 0; i < n; ++i)
    if (points[i][c] == level) at.push_back(i);
  if (at.size() == 1) return {at[0], 1};
  if (at.size() != 2) return {0, 0};
  for (size_t k : {size_t{0}, size_t{1}}) {
    const size_t i = at[k], j = at[1 - k];
    if ((i + 1) % n == j && (points[j] - points[i]).norm() < 2 * kApexReach_mm) return {i, 2};
  }
  return {0, 0};
}

// A traced silhouette's tip (tipAt) on an axis its view shares with another silhouetted view (a
// cap's crown) becomes one point at its height, across at the end of a seam or fold drawn up to
// it (within kApexReach_mm across and kMaxMove_mm of the height, between the tip's neighbours),
// and the end goes onto it, where neither moves more than kMaxMove_mm. Gores drawn to the crown
// in two views then meet there: traced, the front's apex lay 2.7 mm beside the gore drawn at
// x = 0, the hull's top at x = 0 was 13 mm across, and the gore started on its side, missing
// the side view's gore. The first seam end to qualify moves the tip; no other moves it again.
void apexesToSeamEnds(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews)
    for (View other : kAllViews) {
      if (other == v || silhouetteOutlines(sketch, other).empty()) continue;
      const int c = ViewFrame::of(v).canvasCoordinate(sharedAxis(v, other));
      auto& strokes = sketch.view(v).strokes;
      for (Stroke& o : strokes) {
        if (o.type != StrokeType::Silhouette || !o.closed || o.points.size() < 5 || !smoothedTrace(log, o)) continue;
        const size_t n = o.points.size();
        const auto [lo, hi] = span(o.points, c);
        for (double level : {lo, hi}) {
          const auto [first, count] = tipAt(o.points, c, level);
          if (count == 0) continue;
          const size_t last = (first + count - 1) % n;
          const double before = o.points[(first + n - 1) % n][1 - c], after = o.points[(last + 1) % n][1 - c];
          const double tip_lo = std::min(o.points[first][1 - c], o.points[last][1 - c]);
          const double tip_hi = std::max(o.points[first][1 - c], o.points[last][1 - c]);
          bool moved_tip = false;
          for (Stroke& s : strokes) {
            if ((s.type != StrokeType::Seam && s.type != StrokeType::Fold) || s.closed || !s.pair.empty() || s.points.size() < 2 ||
                s.points.size() > kMaxStrokePoints)
              continue;
            for (Eigen::Vector2d* end : {&s.points.front(), &s.points.back()}) {
              if (moved_tip) break;
              Eigen::Vector2d to = o.points[first];
              to[1 - c] = (*end)[1 - c];
              const double across = std::max({0.0, tip_lo - to[1 - c], to[1 - c] - tip_hi});
              const bool between = (before - to[1 - c]) * (after - to[1 - c]) < 0;
              if ((count == 1 && to == o.points[first]) || across > kApexReach_mm || std::abs((*end)[c] - level) > kMaxMove_mm || !between)
                continue;
              std::vector<Eigen::Vector2d> outline;
              for (size_t i = 0; i < n; ++i)
                if (i == first) outline.push_back(to);
                else if (i != last) outline.push_back(o.points[i]);
              const double d = std::max(moved(o.points, outline, true), moved(outline, o.points, true));
              const double e = (to - *end).norm();
              if (d > kMaxMove_mm || e > kMaxMove_mm) continue;
              o.points = std::move(outline);
              *end = to;
              moved_tip = true;
              StrokeConditioning& eo = entry(log, o);
              eo.apex_moved = true;
              eo.moved_mm = std::max(eo.moved_mm, d);
              StrokeConditioning& es = entry(log, s);
              es.ends_snapped = true;
              es.moved_mm = std::max(es.moved_mm, e);
            }
          }
        }
      }
    }
}

}  // namespace

Sketch conditionSketch(Sketch sketch, ConditioningReport& report, Diagnostics& diag) {
  std::map<std::string, StrokeConditioning> log;
  smoothTraces(sketch, log, diag);
  sketch = symmetrizeOutlines(std::move(sketch), diag);
  snapExtents(sketch, log, diag);
  snapVertexCoordinates(sketch, log);
  levelExtentRuns(sketch, log);
  levelPairs(sketch, log);
  closeSlivers(sketch, log);
  bordersOntoOutlines(sketch, log, diag);
  apexesToSeamEnds(sketch, log);
  snapStrokeEnds(sketch, log);
  sketch = mirrorForSymmetry(std::move(sketch), diag);
  report.strokes.clear();
  for (View v : kAllViews)
    for (const Stroke& s : sketch.view(v).strokes) {
      auto it = log.find(s.id);
      if (it == log.end()) continue;
      it->second.points_after = static_cast<int>(s.points.size());
      report.strokes.push_back(it->second);
      log.erase(it);  // a duplicate id (refused by the loader) is reported once
    }
  return sketch;
}

Sketch asModelled(const Sketch& drawn) {
  ConditioningReport report;
  Diagnostics said;
  return conditionSketch(withoutRepeatedPoints(drawn), report, said);
}

}  // namespace sf
