// `symmetry: x` (FORMAT.md): the design is mirror-symmetric about the plane x = 0, and the sketch
// is modelled as such. Canvas millimetres; x is the front and top views' u (view_frame.h).
//
// - Front and top silhouettes are made exactly symmetric: the union (Clipper) of each one's
//   x >= 0 half with its mirror image. Where an outline's point lies more than
//   kSymmetryTolerance_mm from the symmetric one, a warning names the stroke.
// - A front- or top-view border, seam or fold that is not its own mirror image gets one (id
//   "<id> (mirror)", u negated); a pair's mirror is the pair of the two mirror images.
// - A side-view seam or fold that is not paired gets a copy on the model's far side (the side
//   view sees +x; the copy, Stroke::far_side, lies on -x). Side-view borders need none: a border
//   trims the hull through its whole depth.
#pragma once

#include "diagnostics/diagnostic.h"
#include "sketch/sketch.h"

namespace sf {

inline constexpr double kSymmetryTolerance_mm = 1.0;
inline constexpr const char* kMirrorSuffix = " (mirror)";

// The sketch as a symmetric design models it (unchanged without `symmetry: x`).
Sketch mirrorForSymmetry(Sketch sketch, Diagnostics& diag);

}  // namespace sf
