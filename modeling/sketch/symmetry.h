// `symmetry: x` (docs/format.md): the design is mirror-symmetric about the plane x = 0, and the sketch
// is modelled as such. Canvas millimetres; x is the front and top views' u (view_frame.h).
//
// - Front and top silhouettes are made exactly symmetric (symmetrizeOutlines): the union
//   (Clipper) of each one's x >= 0 half with its mirror image. Where an outline's point lies
//   more than kSymmetryTolerance_mm from the symmetric one, a warning names the stroke.
// - A front- or top-view border, seam or fold that is not its own mirror image gets one (id
//   "<id> (mirror)", u negated); a pair's mirror is the pair of the two mirror images. One within
//   kSymmetryTolerance_mm of its own mirror image is made exactly symmetric instead, and where
//   the designer drew both sides, the other stroke is made this one's exact mirror image.
// - A side-view seam or fold that is not paired gets a copy on the model's far side (the side
//   view sees +x; the copy, Stroke::far_side, lies on -x). Side-view borders need none: a border
//   trims the hull through its whole depth.
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"

namespace sf {

inline constexpr double kSymmetryTolerance_mm = 1.0;
inline constexpr const char* kMirrorSuffix = " (mirror)";

// A front or top canvas point's mirror image about u = 0 (world x = 0), and a polyline's, point
// by point; canvas mm.
inline Eigen::Vector2d mirrored(const Eigen::Vector2d& p) { return {-p.x(), p.y()}; }
inline std::vector<Eigen::Vector2d> mirrored(std::vector<Eigen::Vector2d> points) {
  for (auto& p : points) p = mirrored(p);
  return points;
}

// The front and top silhouettes made exactly symmetric (above), outline points within a tenth
// of the target edge of the axis left out. Conditioning does this right after smoothing traces,
// so that what it snaps onto an outline (a border drawn along it) lands on the symmetric one. A
// Code::NotSymmetric warning names an outline that moved more than kSymmetryTolerance_mm; an
// outline with nothing at x >= 0 is left as drawn. Unchanged without `symmetry: x`; cannot fail.
Sketch symmetrizeOutlines(Sketch sketch, Diagnostics& diag);

// The sketch as a symmetric design models it (unchanged without `symmetry: x`): its features
// mirrored, its outlines as symmetrizeOutlines left them. The last step of conditioning, whose
// steps in between keep a symmetric outline symmetric (where one does not, the model is meshed
// whole: tessellate/mirror_halves.h). Cannot fail.
Sketch mirrorForSymmetry(Sketch sketch);

// In a sketch as mirrorForSymmetry made it: the stroke that is `ref`'s mirror image (its copy,
// or the stroke it copies), or `ref` itself when it is its own (silhouettes, strokes on the
// plane, side-view borders). An invalid ref stays invalid; a valid one must index `sketch`
// (strokeAt throws std::out_of_range otherwise).
StrokeRef mirrorStroke(const Sketch& sketch, StrokeRef ref);

}  // namespace sf
