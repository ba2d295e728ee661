// The steps on stroke ends: ends drawn on past the outline trimmed to it, apexes met by the
// seams drawn up to them, ends put onto what they stop short of.
#include "sketch/conditioning_steps.h"

#include "sketch/outline.h"
#include "sketch/stroke_snapping.h"
#include "sketch/validate_sketch.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <optional>

namespace sf::conditioning {

// A seam's or fold's end drawn on past its view's outline, by at most kMaxOvershoot_mm, is
// trimmed to where it crosses into the silhouette (outline.h's clipToRegion): what lies outside
// marks nothing on the model, and a gore drawn on past the crown, its end 0.9 mm over the
// outline, did not go onto the apex (apexesToSeamEnds), so the gores did not meet there and the
// cap came out in one piece. A stroke whose way in is farther from its end (one traced along
// the outline's outside) is as drawn.
void trimOvershoots(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews) {
    const std::vector<Outline> region = silhouetteOutlines(sketch, v);
    for (Stroke& s : sketch.view(v).strokes) {
      if ((s.type != StrokeType::Seam && s.type != StrokeType::Fold) || s.closed || s.points.size() < 2 ||
          s.points.size() > kMaxStrokePoints || region.empty())
        continue;
      if (insideOutlines(region, s.points.front()) && insideOutlines(region, s.points.back())) continue;
      // The outline it crosses at its ends: the one nearest the end outside.
      const Eigen::Vector2d& out = insideOutlines(region, s.points.front()) ? s.points.back() : s.points.front();
      const OutlinePoint near = nearestOnOutlines(region, out);
      if (near.outline < 0) continue;
      const std::optional<std::vector<Eigen::Vector2d>> inner = clipToRegion(s.points, region[static_cast<size_t>(near.outline)].points);
      if (!inner || inner->size() < 2) continue;
      const double length = PolylineArclength(s.points, false).total();
      const double lead = locateOnStroke(s, inner->front()).arclength_mm, tail = length - locateOnStroke(s, inner->back()).arclength_mm;
      if (lead > kMaxOvershoot_mm || tail > kMaxOvershoot_mm) continue;
      StrokeConditioning& e = entry(log, s);
      s.points = *inner;
      e.trimmed = true;
      e.clipped_mm = std::max(e.clipped_mm, length - PolylineArclength(s.points, false).total());
    }
  }
}

namespace {

// How far across a traced apex may go to meet a seam drawn up to it: a cap's crown, level to a
// tenth over a centimetre or more, puts its traced apex anywhere there (a traced cap's side apex
// lay 6.5 mm beside the gore drawn up to the crown). The outline may still move only
// kMaxMove_mm.
constexpr double kApexReach_mm = 10.0;
// How far apart a rounded tip's two points at the extent may be.
constexpr double kTipWidth_mm = 10.0;

// The tip of a closed outline at `level` (canvas coordinate c): its one point there, or two
// neighbours there less than kTipWidth_mm apart (a rounded tip whose second point was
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
    if ((i + 1) % n == j && (points[j] - points[i]).norm() < kTipWidth_mm) return {i, 2};
  }
  return {0, 0};
}

}  // namespace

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

// Seam and border ends within kEndReach_mm of a silhouette or another border of their view go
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
      const double d = snapEnds(s.points, strokes, region, kEndReach_mm);
      if (d <= 1e-9) continue;
      StrokeConditioning& e = entry(log, s);
      e.ends_snapped = true;
      e.moved_mm = std::max(e.moved_mm, d);
    }
  }
}

}  // namespace sf::conditioning
