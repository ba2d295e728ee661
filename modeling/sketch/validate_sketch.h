// Checks of a sketch's geometry and consistency that docs/format.md requires before modeling:
// strokes of 2 to kMaxStrokePoints points, closed, simple, non-degenerate silhouettes in at
// least two views, views that agree on their shared axes, symmetric pairs of the same type
// across views, features that meet their view's silhouette, folds with room to bend. Canvas mm.
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"

#include <algorithm>
#include <cstddef>

namespace sf {

// Two views must agree on a shared axis's extent within this many mm (the snapping tolerance
// the app shows), or within kSharedAxisRelativeTolerance of the larger extent if that is more.
inline constexpr double kSharedAxisTolerance_mm = 1.0;
inline constexpr double kSharedAxisRelativeTolerance = 0.01;

// The tolerance for two views whose silhouettes span [alo, ahi] and [blo, bhi] on their shared axis.
inline double sharedAxisTolerance(double alo, double ahi, double blo, double bhi) {
  return std::max(kSharedAxisTolerance_mm, kSharedAxisRelativeTolerance * std::max(ahi - alo, bhi - blo));
}

// The most points a stroke may have (more is refused: too-many-points).
inline constexpr size_t kMaxStrokePoints = 10000;

// Appends errors and warnings to `diag` (each with its stroke id and JSON path where it has
// one): too-few-points / too-many-points (then nothing else is checked), silhouette-not-closed,
// -zero-area, -self-intersecting, too-few-silhouette-views, the pair-* codes, and, when every
// silhouette is sound, views-disagree (an error past sharedAxisTolerance, a warning below it),
// feature-outside-silhouette and fold-no-room. Returns true when it added no error (errors
// already in `diag` do not count). Judges the sketch as given: pass asModelled(drawn) to judge
// what a run will model. Never throws.
bool validateSketch(const Sketch& sketch, Diagnostics& diag);

// Extent [min, max] (mm) of a view's silhouette points along a world axis the view shows; false
// if the view has no silhouette or does not show the axis.
bool silhouetteExtent(const Sketch& sketch, View view, int world_axis, double& lo, double& hi);

}  // namespace sf
