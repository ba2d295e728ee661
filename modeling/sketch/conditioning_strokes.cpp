// The steps on single strokes: traces smoothed, borders and seams made the runs of the outlines
// they are drawn along.
#include "sketch/conditioning_steps.h"

#include "sketch/freehand.h"
#include "sketch/outline.h"
#include "sketch/stroke_snapping.h"
#include "sketch/validate_sketch.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace sf::conditioning {
namespace {

// Whether a stroke's bends alternate, as a hand's tremble makes them: of its points that lie off
// the chord of their neighbours by more than kBendNoise_mm, more than kAlternatingBends of them
// bend the other way from the one before. A designed curve bends one way between its
// inflections (the corpus's drawn strokes: at most 35 % alternating), a trace either way at
// random (its traced variants: at least 50 %, also sampled every 3 mm).
constexpr double kBendNoise_mm = 0.01;
constexpr double kAlternatingBends = 0.45;
bool bendsAlternate(const Stroke& s) {
  const size_t n = s.points.size();
  std::vector<double> bends;
  for (size_t i = s.closed ? 0 : 1; i < (s.closed ? n : n - 1); ++i) {
    const Eigen::Vector2d a = s.points[(i + n - 1) % n], b = s.points[i], c = s.points[(i + 1) % n];
    const double chord = (c - a).norm();
    if (chord <= 0) continue;
    const Eigen::Vector2d ab = b - a, ac = c - a;
    const double off = (ab.x() * ac.y() - ab.y() * ac.x()) / chord;
    if (std::abs(off) > kBendNoise_mm) bends.push_back(off);
  }
  if (bends.size() < 4) return false;
  size_t alternating = 0;
  for (size_t i = 1; i < bends.size(); ++i) alternating += bends[i] * bends[i - 1] < 0 ? 1 : 0;
  return alternating > kAlternatingBends * static_cast<double>(bends.size() - 1);
}

// Whether a stroke is a trace, with enough points for smoothing to mean something: sampled as
// densely as a tablet traces (the median of its segment lengths under kTraceSampling_mm), or
// with the tremble of a hand in it however it was sampled (bendsAlternate). (The app's own
// traces, resampled every 2 mm at its usual zoom, are smoothed again, by a few hundredths.)
bool traced(const Stroke& s) {
  if (s.points.size() < 8) return false;
  std::vector<double> lengths;
  for (int i = 0; i < s.segmentCount(); ++i) lengths.push_back((s.segmentEnd(i) - s.segmentStart(i)).norm());
  std::nth_element(lengths.begin(), lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2), lengths.end());
  return lengths[lengths.size() / 2] < kTraceSampling_mm || bendsAlternate(s);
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

}  // namespace

// Each traced stroke smoothed and resampled as the app's freehand pen does, then faired, where
// that moves it at most kMaxMove_mm (conditioning.h).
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

namespace {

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
// what clipping drops within kOntoOutline_mm of the outline (a corner's first millimetres) is at most
// a quarter of what it keeps. A border traced just outside the outline, touching it once, is not
// cut down to that touch.
bool mostlyOn(const std::vector<Eigen::Vector2d>& drawn, const std::vector<Eigen::Vector2d>& inner,
              const std::vector<Eigen::Vector2d>& outline) {
  const double kept = PolylineArclength(inner, false).total();
  return lengthNear(drawn, outline, kOntoOutline_mm) - lengthNear(inner, outline, kOntoOutline_mm) <= 0.25 * kept;
}

// A border's end may overshoot the outline's band by kMaxOvershoot_mm, drawn on past the run it
// follows (a top opening traced on past the corners), and be trimmed to it. A border that does
// not reach the silhouette at all (traced a few tenths outside its edge) may lose more, drawn
// across a rounded corner's start (its ends leave the band 30 mm before they end), but never
// more than a quarter of its length: its stretch in the band is most of it, not the half a
// tremble's one point out of the band leaves.
constexpr double kMaxOffOvershoot = 0.25;

// The longest stretch of an open polyline that lies within `tolerance_mm` of the closed outline,
// sampled every tenth of the tolerance, when it runs from within `max_overshoot_mm` of the
// polyline's start to within it of its end, and what it leaves of the two ends together is at
// most `max_total_mm`: the stroke with its overshooting ends trimmed.
std::optional<std::vector<Eigen::Vector2d>> trimmedToBand(const std::vector<Eigen::Vector2d>& polyline,
                                                         const std::vector<Eigen::Vector2d>& outline, double tolerance_mm,
                                                         double max_overshoot_mm, double max_total_mm) {
  struct Sample {
    Eigen::Vector2d p;
    double at;
    size_t segment;
  };
  std::vector<Sample> samples;
  double at = 0;
  for (size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(10 * (b - a).norm() / tolerance_mm)));
    for (int k = 0; k < steps; ++k) samples.push_back({a + (b - a) * (static_cast<double>(k) / steps), at + (b - a).norm() * k / steps, i});
    at += (b - a).norm();
  }
  samples.push_back({polyline.back(), at, polyline.size() - 1});
  size_t best_from = 0, best_to = 0, from = 0;
  bool inside = false;
  for (size_t k = 0; k <= samples.size(); ++k) {
    const bool in = k < samples.size() && distanceToPolyline(outline, true, samples[k].p) <= tolerance_mm;
    if (in && !inside) from = k;
    if (!in && inside && samples[k - 1].at - samples[from].at > samples[best_to].at - samples[best_from].at) best_from = from, best_to = k - 1;
    inside = in;
  }
  const double lead = samples[best_from].at, tail = at - samples[best_to].at;
  if (best_to <= best_from || lead > max_overshoot_mm || tail > max_overshoot_mm || lead + tail > max_total_mm) return std::nullopt;
  std::vector<Eigen::Vector2d> out{samples[best_from].p};
  // The stroke's own points between: the starts of the segments after the first sample's, up to
  // the last sample's.
  for (size_t i = samples[best_from].segment + 1; i <= samples[best_to].segment && i < polyline.size(); ++i)
    if ((polyline[i] - out.back()).norm() > 1e-9) out.push_back(polyline[i]);
  if ((samples[best_to].p - out.back()).norm() > 1e-9) out.push_back(samples[best_to].p);
  return out.size() >= 2 ? std::optional(out) : std::nullopt;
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

// Whether a level stroke (one coordinate the same at every point: a pair levelPairs put at one
// height) would leave that height as the run: an outline whose top slopes a millimetre across a
// bag's width, under an opening drawn level in two views, would part the pair, and so would one
// view's outline top a few tenths above it, the other's not.
bool leftLevel(const std::vector<Eigen::Vector2d>& drawn, const std::vector<Eigen::Vector2d>& run) {
  for (int c : {0, 1}) {
    const bool level = std::all_of(drawn.begin(), drawn.end(), [&](const Eigen::Vector2d& p) { return p[c] == drawn[0][c]; });
    if (level && !std::all_of(run.begin(), run.end(), [&](const Eigen::Vector2d& p) { return p[c] == drawn[0][c]; })) return true;
  }
  return false;
}

// How far an open stroke's ends moved on becoming a run: each end's distance to the run's.
double endsSlid(const std::vector<Eigen::Vector2d>& drawn, const std::vector<Eigen::Vector2d>& run) {
  return std::max((drawn.front() - run.front()).norm(), (drawn.back() - run.back()).norm());
}

// How far making a stroke a run of an outline moves it: each drawn point to the outline, and
// each point of the run back to the stroke (a run bulging away from a chord the stroke cuts), but
// for an open run's ends, which followOutline slid along the outline (onto a vertex, or on to the
// corner the stroke was aimed at): a top traced half a millimetre inside, stopping a millimetre
// short of the corner, moved 1.2 mm by the corner and was left as drawn.
double movedOntoRun(const std::vector<Eigen::Vector2d>& drawn, const std::vector<Eigen::Vector2d>& run, bool run_closed,
                    const std::vector<Eigen::Vector2d>& outline) {
  const double d = moved(drawn, outline, true);
  if (run_closed) return std::max(d, moved(run, drawn, true));
  if (run.size() < 3) return d;
  return std::max(d, moved({run.begin() + 1, run.end() - 1}, drawn, false));
}

}  // namespace

// A border drawn along a silhouette of its view (within kOntoOutline_mm all along, or drawn on past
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
        const AimedEnds aimed{s.points.front(), s.points.back()};  // a part's ends may reach the corners these aim at
        std::optional<std::vector<Eigen::Vector2d>> inner, along;
        if (locate(o->points, s.points.front()) == Side::Outside || locate(o->points, s.points.back()) == Side::Outside) {
          inner = clipToRegion(s.points, o->points);
          if (inner && mostlyOn(s.points, *inner, o->points)) along = followOutline(*inner, o->points, kOntoOutline_mm, kEndReach_mm, aimed);
          if (along) drawn = &*inner;
          else inner.reset();
        }
        if (!along) along = followOutline(s.points, o->points, kOntoOutline_mm, kEndReach_mm, std::nullopt);
        if (!along) {  // its ends drawn on past the outline's band, inside or outside: trimmed to it
          const bool off = !polylineMeetsRegion(s.points, false, o->points);
          const double length = PolylineArclength(s.points, false).total();
          inner = off ? trimmedToBand(s.points, o->points, kOntoOutline_mm, length, kMaxOffOvershoot * length)
                      : trimmedToBand(s.points, o->points, kOntoOutline_mm, kMaxOvershoot_mm, 2 * kMaxOvershoot_mm);
          if (inner) along = followOutline(*inner, o->points, kOntoOutline_mm, kEndReach_mm, aimed);
          if (along) drawn = &*inner;
          else inner.reset();
        }
        if (!along || along->size() < 2 || (!s.pair.empty() && leftLevel(s.points, *along))) continue;
        const double d = movedOntoRun(*drawn, *along, false, o->points), slid = endsSlid(*drawn, *along);
        const size_t followed = along->size();
        if (smoothedTrace(log, s)) endOnLevelRuns(*along, o->points);
        const bool cut = inner || along->size() < followed;
        if (*along == *drawn && !cut) break;
        if (d > kOntoOutline_mm) {  // the run bulges away from a chord the border cuts
          diag.warning(Code::ConditioningSkipped, "Border '" + s.id + "' runs along silhouette '" + o->id + "', but following it would move it by " +
                                                      mm(d) + " (more than " + mm(kOntoOutline_mm) + "); it is modelled as drawn.",
                       s.id);
          break;
        }
        StrokeConditioning& e = entry(log, s);
        if (cut) e.clipped_mm = std::max(0.0, PolylineArclength(s.points, false).total() - PolylineArclength(*along, false).total());
        e.moved_mm = std::max({e.moved_mm, d, slid});
        s.points = std::move(*along);
        e.onto_outline = true;
        break;
      }
    }
  }
}

// A seam drawn along a silhouette of its view (within kOntoOutline_mm all along, its ends drawn
// on past the band trimmed to it) becomes that run of the outline, or, drawn all the way round,
// the whole outline (stroke_snapping's followOutlineAround), as the app's seam pen makes it: a
// gusset's or a round end's seam lies exactly on the outline run it cuts along
// (sketch/outline_seams.h). A seam that leaves the outline somewhere is left as drawn; its part
// along the outline is still that run.
void seamsOntoOutlines(Sketch& sketch, std::map<std::string, StrokeConditioning>& log) {
  for (View v : kAllViews) {
    std::vector<const Stroke*> outlines;
    for (const Stroke& s : sketch.view(v).strokes)
      if (s.type == StrokeType::Silhouette && s.closed && s.points.size() >= 3) outlines.push_back(&s);
    for (Stroke& s : sketch.view(v).strokes) {
      if (s.type != StrokeType::Seam || s.points.size() < 2 || s.points.size() > kMaxStrokePoints) continue;
      for (const Stroke* o : outlines) {
        std::optional<FollowedOutline> along;
        std::optional<std::vector<Eigen::Vector2d>> inner;  // its stretch in the band, ends drawn on past it trimmed
        if (!s.closed) {
          along = followOutlineAround(s.points, o->points, kOntoOutline_mm, kEndReach_mm);
          if (!along && (inner = trimmedToBand(s.points, o->points, kOntoOutline_mm, kMaxOvershoot_mm, 2 * kMaxOvershoot_mm)))
            along = followOutlineAround(*inner, o->points, kOntoOutline_mm, kEndReach_mm);
        } else {  // closed: all of it within the band, the closing segment too, and round the outline
          std::vector<Eigen::Vector2d> ring = s.points;
          ring.push_back(ring.front());
          const double length = PolylineArclength(ring, false).total();
          if (lengthNear(ring, o->points, kOntoOutline_mm) >= (1 - 1e-9) * length && length > 0.5 * PolylineArclength(o->points, true).total())
            along = FollowedOutline{o->points, true};
        }
        if (!along) continue;
        const std::vector<Eigen::Vector2d>& drawn = inner ? *inner : s.points;
        double d = movedOntoRun(drawn, along->points, along->closed, o->points);
        if (along->points == s.points && along->closed == s.closed) break;
        if (d > kOntoOutline_mm) continue;  // the run bulges away from a chord the seam cuts
        StrokeConditioning& e = entry(log, s);
        if (!along->closed) d = std::max(d, endsSlid(drawn, along->points));
        if (inner) e.clipped_mm = std::max(0.0, PolylineArclength(s.points, false).total() - PolylineArclength(*inner, false).total());
        s.points = std::move(along->points);
        s.closed = along->closed;
        e.onto_outline = true;
        e.moved_mm = std::max(e.moved_mm, d);
        break;
      }
    }
  }
}

}  // namespace sf::conditioning
