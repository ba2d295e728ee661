// Seams along an outline (docs/format.md, "Seams along an outline"): a seam stroke that runs along
// a run of its view's outline from one of its ends (a closed one: anywhere) is that run there;
// where it leaves the outline it is an ordinary seam from there on, and a stretch along the
// outline in an open seam's middle only passes the outline. On the visual hull it cuts the
// run's wall (the surface the run extrudes to) from the walls of the other views along both of
// the wall's edges: a gusset, an end panel, a round end, a bottom. The part of a stroke off the
// outline is an ordinary seam. This file finds the runs in the view's canvas (mm); the creases
// they cut on the hull are tessellate/crease_seams.h's.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

// A seam point this close to an outline (canvas mm) is on it: the snapping tolerance of the
// canvas's border and seam pens and of conditioning (kMaxMove_mm).
inline constexpr double kSeamOnOutline_mm = 1.0;
// A stretch of seam on an outline shorter than this (mm) is a seam ending on the outline, not
// one running along it: a stroke aimed at the outline crosses its band over a few millimetres.
inline constexpr double kMinOutlineRun_mm = 5.0;

// One run of a seam along one silhouette of its view.
struct OutlineRun {
  int outline = -1;           // the silhouette's index among the view's strokes
  std::vector<int> segments;  // that stroke's segments the run covers (for at least half their length), ascending
};

struct SeamAlongOutlines {
  std::vector<OutlineRun> runs;                   // empty: the seam follows no outline
  std::vector<std::vector<Eigen::Vector2d>> off;  // the parts off every outline, open polylines (canvas mm), in order
  bool alongOutline() const { return !runs.empty(); }
};

// Splits `seam` (a seam stroke of `view`) into its runs along the view's closed silhouettes and
// the parts off them. An off part that adjoins a run starts (or ends) at the run's last point, so
// that it reaches the outline. A seam off every outline comes back with no runs and `off` its
// own polyline (a closed one's first point repeated at its end).
SeamAlongOutlines seamAlongOutlines(const Sketch& sketch, View view, const Stroke& seam);

// True when `s` is a seam with a run along an outline of its view.
bool isOutlineSeam(const Sketch& sketch, View view, const Stroke& s);

}  // namespace sf
