// Input conditioning: what the application does to a pen trace, done to every sketch whatever
// wrote it (a project file from another tool, a vectorized scan, a tablet trace), before it is
// validated and modelled. Canvas millimetres.
//
// - First, a closed stroke whose end runs on over its start (up to kMaxLoopOverrun_mm) is joined
//   to it, and loops no wider than kEndReach_mm, where the pen crossed its own line, are cut
//   out (sketch/stroke_loops.h). A wider self-crossing is left for validation to refuse.
// - A traced stroke (its points closer than kTraceSampling_mm apart, as a tablet samples, or its
//   bends alternating at random, as a hand's tremble makes them, however far apart) is
//   smoothed and resampled as the app's freehand pen does (sketch/freehand: the corners drawn
//   kept), at kTracedSpacing_mm, then faired (fairTrace: the jitter smoothing leaves taken out;
//   held closer to the smoothed trace where that is needed to stay within kMaxMove_mm). How far
//   a trace moved counts each sample by the middle of its own and its two neighbours' distances
//   to the result: one sample the tremble threw off the line is not the stroke moving.
// - With `symmetry: x`, the front and top outlines are then made exactly symmetric, before the
//   steps below snap anything onto them, and as the last step the features get their mirror
//   images (sketch/symmetry.h).
// - Views whose silhouettes nearly agree on the axis they share (within the validation's
//   tolerance) are made to agree exactly: both views' strokes are mapped linearly along that
//   axis onto the extent halfway between their silhouette extents (which of the two is off is
//   not known; the app's snapping while drawing leaves nothing to do here).
// - A traced silhouette's points within a quarter millimetre of an earlier view's outline vertex
//   coordinate on the shared axis go exactly there, as the app puts them, except where that
//   would make a level run along the outline's extent shorter than 8 mm (an apex the smoothing
//   rounded keeps its tip). A designed silhouette's points go only onto the earlier view's
//   extent, and only within a quarter millimetre of a run drawn there (a corner bevelled a
//   tenth of a millimetre); its other heights are as drawn.
// - A traced silhouette's nearly level run along its extent on an axis its view shares with
//   another silhouetted view (segments within 3 degrees, points within 1.5 mm, a hand's slow
//   wobble, at least 8 mm long, turning down into a side within 20 mm past an end: a crown stays
//   rounded), and a stretch of it between two corners within 1.5 mm of the extent, go to that
//   extent (a straight bottom is level), with what lies between two such runs within 1.5 mm of
//   it (kLevelBand_mm).
// - A traced silhouette's tip on a shared axis (a cap's crown: its one extreme point, or two
//   there under 10 mm apart) becomes one point at its height, at a seam or fold end drawn up to
//   it within 10 mm, and the end goes onto it, where neither moves more than kMaxMove_mm: gores
//   drawn to the crown in two views meet there.
// - A traced silhouette's points within 0.05 mm of its extent on a shared axis where the other
//   view's silhouette runs level go onto it (closer, they leave the hull a sliver face).
// - A pair of strokes both drawn level on their views' shared axis, within kMaxMove_mm of one
//   height, go to that height (with the run of the outline under a border pair): the two
//   extrusions then cut the hull along one curve. A traced outline's points of those views
//   within a quarter millimetre of it go onto it.
// - A border drawn along a silhouette of its view (within kOntoOutline_mm all along) becomes that
//   run of the outline, as the app's border pen makes it; one drawn on past the outline at an
//   end is first cut where it leaves the silhouette (what lies outside trims nothing), and one
//   whose ends leave the outline's band is trimmed to its stretch in it; a traced
//   one that leaves it at the foot of a rounded corner (within kMaxMove_mm of a level run, a few
//   millimetres on) ends where the run ends. What is cut is reported as clipped, not moved.
// - A seam drawn along a silhouette of its view (within kOntoOutline_mm all along) becomes that run
//   of the outline, or the whole outline when it goes all the way round (a seam along an
//   outline: sketch/outline_seams.h).
// - A seam's or border's end within kEndReach_mm of a silhouette or another border of its view
//   goes onto it, as the app's pens put it; a border or seam made a run of the outline ends on
//   the outline's corner when it stops within kEndReach_mm of it.
// Nothing else is moved more than kMaxMove_mm (a level run and an outline run up to 1.5 mm; an
// end carried on to what it was aimed at up to kEndReach_mm along it; the symmetric outlines of
// `symmetry: x` warn past kSymmetryTolerance_mm): a change that would move a stroke farther is
// not made.
// Where that leaves a trace unsmoothed, two views' extents apart or a border off its outline, a
// warning names the stroke; the other steps are just not made there.
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"

#include <string>
#include <vector>

namespace sf {

inline constexpr double kTracedSpacing_mm = 2.0;  // what a trace is smoothed and resampled at
// A stroke sampled closer (median segment) is a trace: a tablet sampling every kTracedSpacing_mm
// or closer, whose tremble and whose resampling of short segments lengthen them (a corpus
// traced every 2 mm came out at 2.0-2.2 mm, and 9 of its 108 traced designs were modelled as
// drawn, tremble and all).
inline constexpr double kTraceSampling_mm = 1.25 * kTracedSpacing_mm;
inline constexpr double kMaxMove_mm = 1.0;
// How near an outline run a border or a seam must lie all along (once smoothed, if traced) to
// be that run, and how far making it the run may move it: a hand traces the art's line a few
// tenths to either side (the corpus's habits: up to 0.6 mm), and smoothing leaves a few tenths
// of its noise and wobble on each of the two strokes (the worst: 1.06 mm apart).
inline constexpr double kOntoOutline_mm = 1.5;
// How far a traced outline's run along its extent may stray from it and still be levelled onto
// it: a hand's slow wobble over the art (up to 0.6 mm either way over 40-120 mm) lifted a traced
// boot's sole 1.15 mm off level in places, and the bottom was levelled only between them.
inline constexpr double kLevelBand_mm = 1.5;
// How far a seam's or border's end may stop short of the outline, border or corner it was aimed
// at and still reach it: a hand lifts the pen a millimetre or two early (the app's pens snap
// within 6 px, 3 mm at their usual 2 px/mm), and a seam that stops short leaves a slit.
inline constexpr double kEndReach_mm = 3.0;
// How far a hand-closed outline's end may run on over its start and still be joined to it there
// (the corpus's habits: up to 4 mm).
inline constexpr double kMaxLoopOverrun_mm = 10.0;

// What conditioning changed in one stroke.
struct StrokeConditioning {
  std::string stroke;
  bool smoothed = false;        // smoothed and resampled as a freehand trace
  bool extent_snapped = false;  // its view mapped onto another view's extent, or both onto the one halfway
  bool vertices_snapped = false;  // points put at another view's outline vertex coordinates
  bool onto_outline = false;    // a border or seam drawn along a silhouette made that run of the outline
  bool levelled = false;       // put at one height: a level pair, the outline run under a border pair, a traced run along an extent
  bool ends_snapped = false;    // a seam's or border's ends put onto the outline or border they stopped short of
  bool apex_moved = false;      // its tip made one point at a seam's end drawn up to it (a cap's crown)
  bool loops_cut = false;       // a closed stroke's end run on over its start joined to it, or a small loop cut out
  int points_before = 0, points_after = 0;
  double moved_mm = 0;          // the farthest any of its points moved (to the new polyline)
  bool trimmed = false;         // a seam's or fold's end drawn on past the outline cut back to it
  double clipped_mm = 0;        // how much shorter a border, seam or fold drawn on past its outline came out
};

struct ConditioningReport {
  std::vector<StrokeConditioning> strokes;  // the strokes changed, in view and stroke order
};

// `sketch` conditioned (canvas mm), `report` refilled with the strokes changed; warnings
// (Code::ConditioningSkipped) for changes not made because they would move a stroke more than
// kMaxMove_mm, and with `symmetry: x` Code::NotSymmetric for an outline not symmetric within
// kSymmetryTolerance_mm. Never an error: strokes with more points than validation accepts are
// left for validation to refuse. Its callers drop repeated points first (withoutRepeatedPoints).
Sketch conditionSketch(Sketch sketch, ConditioningReport& report, Diagnostics& diag);

// The sketch as the pipeline models it (repeated points dropped, conditioned), for the checks
// made before a run (the project loader's validation, the live preview's), which must judge
// what will be modelled; what conditioning says is left to the run's report.
Sketch asModelled(const Sketch& drawn);

}  // namespace sf
