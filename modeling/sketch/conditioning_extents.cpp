// The steps that make views agree on the axes they share: their silhouettes' extents, and a
// later view's outline vertices at an earlier view's vertex coordinates.
#include "sketch/conditioning_steps.h"

#include "sketch/stroke_snapping.h"
#include "sketch/validate_sketch.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <cmath>

namespace sf::conditioning {
namespace {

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

}  // namespace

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

namespace {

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

}  // namespace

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

}  // namespace sf::conditioning
