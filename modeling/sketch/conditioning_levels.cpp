// The steps that put strokes at one height on a shared axis: a traced outline's runs along its
// extent, pairs drawn level, and a traced outline's points just off a level the other view runs at.
#include "sketch/conditioning_steps.h"

#include "sketch/outline.h"
#include "sketch/validate_sketch.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

namespace sf::conditioning {
namespace {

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

// Points within `tolerance_mm` of `level` (canvas coordinate c) go onto it. Returns the
// farthest one moved (0: none).
double ontoLevel(std::vector<Eigen::Vector2d>& points, int c, double level, double tolerance_mm) {
  double d = 0;
  for (Eigen::Vector2d& p : points)
    if (p[c] != level && std::abs(p[c] - level) <= tolerance_mm) d = std::max(d, std::abs(p[c] - level)), p[c] = level;
  return d;
}

// How steep a traced outline's segment may run and still belong to a level run: 3 degrees, far
// steeper than the tenths a tablet's tremble leaves over a faired straight edge, and flatter than
// the first facet of a corner rounded tighter than about 20 mm (a larger one's foot within
// kLevelBand_mm of the level is levelled with it).
constexpr double kLevelSlope = 0.05;

// How far past a level run's end a straight edge drawn level turns down into its side (a bag's
// rounded corner, up to a radius of about 55 mm) and a dome's crown does not (one of 80 mm
// radius or more turns less than 15 degrees there): the run is a crown's top, which must stay
// rounded. Levelled, a cap's crown became a plateau 20 mm across, and a gore seam drawn down
// from the top of the front view started 13 mm down the plateau's side.
constexpr double kCornerReach_mm = 20.0;
constexpr double kCornerSteepness = 0.364;  // tan 20 degrees

// The stretch of a closed outline through `seed` between two corners (turns over kCornerTurn,
// the smoothing's), every point of it within kLevelBand_mm of `level` (canvas coordinate c): a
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
      if (std::abs(points[i][c] - level) > kLevelBand_mm) return std::vector<size_t>{};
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
// than kLevelSlope, within kLevelBand_mm of the level. Nothing is marked for a run shorter than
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
    return std::abs(d[c]) <= kLevelSlope * std::abs(d[1 - c]) && std::abs(points[to][c] - level) <= kLevelBand_mm;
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
// not asked: every point between must lie within kLevelBand_mm of `level`): a wobble of the
// trace that splits one level run in two (a traced backpack's bottom rose 0.5 mm over 30 mm,
// steeper than a level run's segments, and the bottom opening along it came out as two holes).
void fillLevelGaps(const std::vector<Eigen::Vector2d>& points, int c, double level, std::vector<bool>& on) {
  const size_t n = points.size();
  for (size_t start = 0; start < n; ++start) {
    if (!on[start] || on[(start + 1) % n]) continue;  // the last point of a marked run
    size_t end = (start + 1) % n;
    while (!on[end] && std::abs(points[end][c] - level) <= kLevelBand_mm) end = (end + 1) % n;
    if (!on[end]) continue;  // the outline leaves the band before the next run
    for (size_t i = (start + 1) % n; i != end; i = (i + 1) % n) on[i] = true;
  }
}

}  // namespace

// A traced silhouette's run along its extent on an axis its view shares with another silhouetted
// view goes onto that extent (a clutch's bottom, a tote's top, a box's side): the nearly level
// run (markLevelRun) through each point within kLevelBand_mm of the extent. Traced, such a run
// wobbles a few tenths about the extent, and its corners keep their own tremble. Where the other view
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
            if (std::abs(s.points[i][c] - level) <= kLevelBand_mm && !on[i]) markLevelRun(s.points, c, level, i, on);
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

namespace {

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

// The extent on the shared axis that a silhouette of each view runs level along (coordinate ca
// of view va, cb of vb), when a border pair's `height` (the middle of its range) lies within
// kOntoOutline_mm of it: a cap's band traced a few tenths inside the rim in both views, whose
// outlines snapExtents and levelExtentRuns put on one level. (An outline that only touches the
// extent at a corner, its top sloping away, does not say where the rim is.)
std::optional<double> sharedOutlineExtent(const Sketch& sketch, View va, int ca, View vb, int cb, double height) {
  auto extents = [&](View v, int c) {
    std::vector<double> out;
    for (const Stroke& o : sketch.view(v).strokes)
      if (o.type == StrokeType::Silhouette && o.closed && !o.points.empty()) {
        const auto [olo, ohi] = span(o.points, c);
        out.push_back(olo), out.push_back(ohi);
      }
    return out;
  };
  const std::vector<double> b = extents(vb, cb);
  for (double e : extents(va, ca))
    if (std::find(b.begin(), b.end(), e) != b.end() && std::abs(height - e) <= kOntoOutline_mm &&
        runsLevelAt(sketch, va, ca, e) && runsLevelAt(sketch, vb, cb, e))
      return e;
  return std::nullopt;
}

}  // namespace

// A pair of strokes both drawn level along the axis their views share (a bag's opening, a
// boot's top line or a cap's band seen from the front and the side), all of whose points lie
// within kMaxMove_mm of one height, go to that height (the middle of their range; a border pair
// beside the outlines' shared extent, to that extent). Such a pair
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
      // A border pair beside the outlines' shared extent goes onto it: the outlines say where
      // the rim is, and taking one of them to the pair's height would part the views.
      const double middle = 0.5 * (lo + hi);
      const std::optional<double> extent =
          a.type == StrokeType::Border ? sharedOutlineExtent(sketch, va, ca, partner->view, cb, middle) : std::nullopt;
      const double level = extent ? *extent : middle;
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

namespace {

// How near the level a tip's point is already on it: the report's tolerance for a model point
// beyond an outline (constraint_figures' kProtrusionTolerance_mm).
constexpr double kTipSliver_mm = 0.05;


}  // namespace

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

}  // namespace sf::conditioning
